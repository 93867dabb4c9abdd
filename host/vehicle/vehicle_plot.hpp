// `kingpin vehicle --plot`: the curves an engineer reads for each motion
// swept, described as a view::Figure for a back end to draw:
//   roll:  camber to the ground of each wheel; roll-centre height and
//          lateral position, front and rear
//   rack or steer: left and right road-wheel steer angles (left turn +),
//          and front Ackermann % where the rack alone moves the wheels
//          (any other input away from design adds bump, roll or pitch
//          steer, which swamps the ratio near straight ahead)
//   heave: camber, toe (front and rear left), track, roll-centre height
//   pitch: wheel travel (front and rear left), anti-dive, anti-lift and
//          anti-squat
// One input moving: its panels against it. Several on one path: all their
// panels against the path (the first input moving), the page's title
// naming everything that moves. A grid: each input's panels against it, as
// points. Inputs held away from design are named in the title too.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "common/column_ranges.hpp"
#include "common/scratch_dir.hpp"
#include "view/figure.hpp"

#include "vehicle/car.hpp"
#include "vehicle/vehicle_columns.hpp"
#include "vehicle/vehicle_record.hpp"
#include "vehicle/vehicle_sweep.hpp"

namespace kingpin::host {

// The plot of one run, its data streamed to a scratch file row by row as
// the rows are solved (none kept in memory), drawn at the end.
// What a plot draws: per motion swept, panels of curves against it.
struct PlotCurve {
  VehicleColumn column;
  const char* title;
  bool negate;  // a right wheel's steer, counted left turn +
};
struct PlotPanel {
  std::string y_label;
  std::vector<PlotCurve> curves;
};
struct PlotMotion {
  VehicleColumn x_column;
  std::string x_label;
  std::vector<PlotPanel> panels;
};

// What a request's plot draws: row by row of the page, and what moves
// (and what is held away from design) if more than one input is given.
struct PlotPage {
  std::string subtitle;
  std::vector<PlotMotion> rows;
};
PlotPage plot_page(const VehicleRequest& q, const Car& car);

class VehiclePlot {
 public:
  VehiclePlot(std::string title, const Car& car, const VehicleRequest& q);
  void add(const VehicleRecord& row);
  // The page over the rows added (their data lives as long as this
  // object); std::runtime_error when the data could not be written.
  view::Figure figure();

 private:
  std::string title_;
  bool grid_;
  std::vector<PlotMotion> motions_;
  std::vector<size_t> data_columns_;  // the vehicle columns in the data file, in order
  size_t data_column(VehicleColumn c) const;
  ScratchDir dir_;
  std::string data_;
  std::ofstream csv_;
  ColumnRanges ranges_;
};

}  // namespace kingpin::host
