#include "sweep/sweep_plot.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kingpin::host {
namespace {

struct PanelSpec {
  const char* x_column;
  const char* y_column;
  const char* x_label;
  const char* y_label;
};

constexpr size_t kPanelsPerRow = 3;

}  // namespace

SweepPlot::SweepPlot(std::string title, const SweepRequest& q)
    : title_(std::move(title)), request_(q), data_(dir_.file("data.csv")), data_file_(data_), csv_(data_file_) {}

view::Figure SweepPlot::figure() {
  const SweepRequest& q = request_;
  const bool travel = q.travel.present && q.travel.from != q.travel.to;
  const bool rack = q.rack.present && q.rack.from != q.rack.to;
  std::vector<PanelSpec> panels;
  if (travel || !rack) {
    panels.push_back({"travel_mm", "camber_deg", "wheel travel (mm)", "camber (deg)"});
    panels.push_back({"travel_mm", "toe_deg", "wheel travel (mm)", "toe (deg, toe-in +)"});
    panels.push_back({"travel_mm", "caster_deg", "wheel travel (mm)", "caster (deg)"});
  }
  if (rack) {
    panels.push_back({"rack_mm", "steer_deg", "rack travel (mm)", "steer (deg, left +)"});
    panels.push_back({"rack_mm", "tro_x", "rack travel (mm)", "tie-rod outer X (mm)"});
    panels.push_back({"rack_mm", "tro_z", "rack travel (mm)", "tie-rod outer Z (mm)"});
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
    c.x_column = static_cast<int>(sweep_column(p.x_column)) + 1;
    c.y_column = static_cast<int>(sweep_column(p.y_column)) + 1;
    f.rows.back().push_back({p.x_label, p.y_label, {c}});
  }
  return f;
}

}  // namespace kingpin::host
