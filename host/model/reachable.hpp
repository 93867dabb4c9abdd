// Where a linkage stops closing: the ends of the reachable stretch of a
// straight path in (travel, rack), found by marching and bisection.
#pragma once

#include <string>

#include "common/math_double.hpp"
#include "kinematics/linkage.hpp"

namespace kingpin::host {

struct ReachableSpan {
  bool low_found;  // false: reachable for the whole search span
  bool high_found;
  Target<double> low;
  Target<double> high;
};

// Along the line through `start` (solved in `pose`) with direction
// `direction` (in travel, rack), up to kSearchSpanMm either way.
ReachableSpan reachable_span(const Linkage<double>& linkage, const Pose<double>& pose,
                             const Target<double>& start, const Target<double>& direction);

// "travel 80 mm, rack 0 mm cannot be reached: ..." for a target `failed`
// the double engine could not reach from `start`, solved in `pose`.
std::string unreachable_message(const Linkage<double>& linkage, const Pose<double>& pose,
                                const Target<double>& start, const Target<double>& failed);

}  // namespace kingpin::host
