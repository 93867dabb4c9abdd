#include "vehicle/ackermann.hpp"

#include <cmath>

#include "common/degrees.hpp"

namespace kingpin::host {

std::optional<double> ackermann_pct(double left_deg, double right_deg, double wheelbase,
                                    double track) {
  const double mean = 0.5 * (left_deg + right_deg);
  if (!(std::fabs(mean) >= kMinAckermannSteerDeg)) return std::nullopt;
  // In a left turn the left wheel is the inner one; in a right turn the
  // right one, and the angles count the other way.
  const bool left_turn = mean > 0;
  const double inner = (left_turn ? left_deg : -right_deg) * kRadPerDeg;
  const double outer = (left_turn ? right_deg : -left_deg) * kRadPerDeg;
  const double ideal = std::atan2(wheelbase * std::sin(outer),
                                  wheelbase * std::cos(outer) - track * std::sin(outer));
  return 100.0 * (inner - outer) / (ideal - outer);
}

}  // namespace kingpin::host
