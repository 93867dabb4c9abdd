#include "replay/replay_plot.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "can/messages.hpp"
#include "common/printf_string.hpp"

namespace kingpin::host {

view::Figure replay_figure(ScratchDir& dir, const std::string& title, uint64_t start_us,
                           const std::vector<ReplayRow>& rows) {
  std::string data[can::kCorners];
  size_t points[can::kCorners] = {};
  {
    std::ofstream out[can::kCorners];
    for (int c = 0; c < can::kCorners; ++c) {
      data[c] = dir.file(std::string(can::kCornerNames[c]) + ".dat");
      out[c].open(data[c]);
    }
    for (const ReplayRow& r : rows) {
      const ReplayDecoded v = decode_replay_row(r);
      if (!v.valid) continue;
      const double t = static_cast<double>(r.time_us - start_us) * 1e-6;
      out[r.corner] << printf_string("%.6f %.3f %.3f\n", t, v.camber_deg, v.toe_deg);
      ++points[r.corner];
    }
    for (int c = 0; c < can::kCorners; ++c) {
      out[c].close();
      if (!out[c]) throw std::runtime_error("--plot: cannot write the plot's data to " + data[c]);
    }
  }
  view::Panel camber{"log time (s)", "camber (deg)", {}};
  view::Panel toe{"log time (s)", "toe (deg, toe-in +)", {}};
  for (int c = 0; c < can::kCorners; ++c) {
    if (points[c] == 0) continue;
    camber.curves.push_back({data[c], 1, 2, false, can::kCornerNames[c]});
    toe.curves.push_back({data[c], 1, 3, false, can::kCornerNames[c]});
  }
  if (camber.curves.empty()) throw std::runtime_error("--plot: no valid rows to draw");
  view::Figure f;
  f.title = title;
  f.legend = view::Legend::outside_right;
  f.separator = view::Separator::whitespace;
  f.rows = {{camber}, {toe}};
  return f;
}

}  // namespace kingpin::host
