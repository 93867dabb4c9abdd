#include "model/reachable.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "common/format_fixed.hpp"
#include "kinematics/solver.hpp"

namespace kingpin::host {
namespace {

constexpr double kSearchSpanMm = 1000.0;
constexpr int kBisections = 40;  // 2 mm / 2^40: far below any reported digit

Target<double> along(const Target<double>& at, const Target<double>& d, double s) {
  return {at.travel + s * d.travel, at.rack + s * d.rack};
}

// Marches from `start` toward distance `span` along `dir`; returns whether a
// limit was found, and if so the last solvable target on the path.
bool find_limit(const Linkage<double>& k, Pose<double> pose, const Target<double>& start,
                const Target<double>& dir, double span, Target<double>& limit) {
  const Target<double> far = along(start, dir, span);
  const SolveReport<double> report = march(k, pose, start, far);
  if (report.status == SolveStatus::ok) return false;
  // The failing sub-step lies one sub-step beyond `reached`.
  const int n = detail::substeps_for(start, far);
  const double step = span / n;
  const double reached = (report.substeps - 1) * step;
  double good = reached;
  double bad = reached + step;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (good + bad);
    Pose<double> trial = pose;
    const SolveReport<double> r = march(k, trial, along(start, dir, good), along(start, dir, mid));
    if (r.status == SolveStatus::ok) {
      good = mid;
      pose = trial;
    } else {
      bad = mid;
    }
  }
  limit = along(start, dir, good);
  return true;
}

// The coordinate that orders points on a path of direction `dir`.
double travel_or_rack(const Target<double>& t, const Target<double>& dir) {
  return dir.travel != 0.0 ? t.travel : t.rack;
}

bool dir_negative(const Target<double>& dir) {
  return (dir.travel != 0.0 ? dir.travel : dir.rack) < 0.0;
}

}  // namespace

ReachableSpan reachable_span(const Linkage<double>& k, const Pose<double>& pose,
                             const Target<double>& start, const Target<double>& direction) {
  const double scale = std::fmax(std::fabs(direction.travel), std::fabs(direction.rack));
  const Target<double> d = {direction.travel / scale, direction.rack / scale};
  ReachableSpan span{};
  span.high_found = find_limit(k, pose, start, d, kSearchSpanMm, span.high);
  span.low_found = find_limit(k, pose, start, d, -kSearchSpanMm, span.low);
  return span;
}

std::string unreachable_message(const Linkage<double>& k, const Pose<double>& pose,
                                const Target<double>& start, const Target<double>& failed) {
  const Target<double> dir = {failed.travel - start.travel, failed.rack - start.rack};
  ReachableSpan span = reachable_span(k, pose, start, dir);
  // reachable_span orders its ends along `dir`; report them low to high.
  const double key_low = travel_or_rack(span.low, dir);
  const double key_high = travel_or_rack(span.high, dir);
  if (span.low_found && span.high_found ? key_low > key_high : dir_negative(dir)) {
    std::swap(span.low, span.high);
    std::swap(span.low_found, span.high_found);
  }
  const bool travel_varies = dir.travel != 0.0;
  const bool rack_varies = dir.rack != 0.0;
  auto end = [&](bool found, const Target<double>& t, const char* beyond) {
    if (!found) return std::string(beyond);
    std::string s;
    if (travel_varies) s += "travel " + format_fixed(t.travel, 2);
    if (travel_varies && rack_varies) s += ", ";
    if (rack_varies) s += "rack " + format_fixed(t.rack, 2);
    return s;
  };
  std::string msg =
      "travel " + format_fixed(failed.travel, 2) + " mm, rack " + format_fixed(failed.rack, 2) +
      " mm cannot be reached (a link cannot close): along this path the linkage closes from " +
      end(span.low_found, span.low, "beyond the search span") + " to " +
      end(span.high_found, span.high, "beyond the search span") + " mm";
  if (travel_varies && !rack_varies) msg += " at rack " + format_fixed(failed.rack, 2) + " mm";
  if (rack_varies && !travel_varies) msg += " at travel " + format_fixed(failed.travel, 2) + " mm";
  return msg;
}

}  // namespace kingpin::host
