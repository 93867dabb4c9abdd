// The definition of ackermann.hpp's template, for a number type other than
// double (ackermann.cpp instantiates double).
#pragma once

#include <cmath>

#include "common/degrees.hpp"
#include "kinematics/number_traits.hpp"
#include "vehicle/ackermann.hpp"

namespace kingpin::host {

template <typename T>
std::optional<T> ackermann_pct(const T& left_deg, const T& right_deg, const T& wheelbase,
                               const T& track) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const T mean = T(0.5) * (left_deg + right_deg);
  if (!(Math<T>::abs(mean) >= T(kMinAckermannSteerDeg))) return std::nullopt;
  // In a left turn the left wheel is the inner one; in a right turn the
  // right one, and the angles count the other way.
  const bool left_turn = mean > T(0);
  const T inner = (left_turn ? left_deg : -right_deg) * T(kRadPerDeg);
  const T outer = (left_turn ? right_deg : -left_deg) * T(kRadPerDeg);
  const T ideal = atan2(wheelbase * sin(outer), wheelbase * cos(outer) - track * sin(outer));
  return T(100.0) * (inner - outer) / (ideal - outer);
}

}  // namespace kingpin::host
