#include "sweep/sweep_plot.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/column_label.hpp"

namespace kingpin::host {
namespace {

// One panel: y against x, each axis labelled.
struct PanelSpec {
  Column x_column;
  Column y_column;
  std::string x_label;
  std::string y_label;
};

// y against wheel travel.
PanelSpec against_travel(Column y) {
  return {Column::travel_mm, y, "wheel travel (mm)", axis_label(info(y))};
}
// y against the rack.
PanelSpec against_rack(Column y) {
  return {Column::rack_mm, y, axis_label(info(Column::rack_mm)), axis_label(info(y))};
}

constexpr size_t kPanelsPerRow = 3;

}  // namespace

SweepPlot::SweepPlot(std::string title, const SweepRequest& q)
    : title_(std::move(title)),
      request_(q),
      data_(dir_.file("data.csv")),
      data_file_(data_),
      csv_(data_file_) {}

view::Figure SweepPlot::figure() {
  const SweepRequest& q = request_;
  const bool travel = swept(q.travel);
  const bool rack = swept(q.rack);
  std::vector<PanelSpec> panels;
  if (travel || !rack) {
    panels.push_back(against_travel(Column::camber_deg));
    panels.push_back(against_travel(Column::toe_deg));
    panels.push_back(against_travel(Column::caster_deg));
  }
  if (rack) {
    panels.push_back(against_rack(Column::steer_deg));
    panels.push_back(against_rack(Column::tro_x));
    panels.push_back(against_rack(Column::tro_z));
  }
  data_file_.close();
  if (!data_file_) throw std::runtime_error("--plot: cannot write the plot's data to " + data_);

  view::Figure f;
  f.title = title_;
  f.marks = q.grid ? view::Marks::points : view::Marks::lines;
  f.header_lines = 1;
  for (size_t i = 0; i < panels.size(); ++i) {
    if (i % kPanelsPerRow == 0) f.rows.emplace_back();
    const PanelSpec& p = panels[i];
    view::Curve c;
    c.data = data_;
    c.x_column = csv_position(p.x_column);
    c.y_column = csv_position(p.y_column);
    f.rows.back().push_back({p.x_label, p.y_label, {c}});
  }
  return f;
}

}  // namespace kingpin::host
