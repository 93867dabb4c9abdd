// A figure as data: pages of panels of curves, each curve naming the
// columns of a data file its describer wrote. sweep/, vehicle/ and replay/
// describe their plots as a Figure; a back end (view/gnuplot_figure.hpp)
// draws it. Every string here (titles, labels, legends, data paths) is
// data: no back end lets it become code in the language it writes.
#pragma once

#include <string>
#include <vector>

namespace kingpin::host::view {

struct Curve {
  std::string data;  // the data file
  int x_column = 1;  // columns count from 1
  int y_column = 2;
  bool negate_y = false;  // draw -y (a right wheel's steer, left turn +)
  std::string legend;     // empty: no entry in the key
};

struct Panel {
  std::string x_label;
  std::string y_label;
  std::vector<Curve> curves;
};

enum class Marks { lines, points };
enum class Legend { none, top_left, outside_right };
enum class Separator { comma, whitespace };

struct Figure {
  std::string title;
  // Rows of panels, left to right; a row shorter than the longest leaves
  // its last cells empty.
  std::vector<std::vector<Panel>> rows;
  Marks marks = Marks::lines;
  Legend legend = Legend::none;
  Separator separator = Separator::comma;
  int header_lines = 0;  // lines at the top of every data file that are not data
};

}  // namespace kingpin::host::view
