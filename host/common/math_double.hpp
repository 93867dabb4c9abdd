// kingpin::Math<double>: the host's number type for the kinematics
// templates in firmware/kinematics (the contract is in number_traits.hpp).
#pragma once

#include <cmath>

#include "kinematics/number_traits.hpp"

namespace kingpin {

template <>
struct Math<double> {
  static constexpr double kDegPerRad = 57.295779513082320876798154814105;

  static double from_int(int n) { return static_cast<double>(n); }
  static double from_ratio(int num, int den) {
    return static_cast<double>(num) / static_cast<double>(den);
  }
  static double sqrt(double a) { return std::sqrt(a); }
  static double abs(double a) { return std::fabs(a); }
  static double atan2_deg(double y, double x) { return std::atan2(y, x) * kDegPerRad; }
  static double asin_deg(double s) {
    return std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s)) * kDegPerRad;
  }
  static void sin_cos_deg(double a, double& s, double& c) {
    s = std::sin(a / kDegPerRad);
    c = std::cos(a / kDegPerRad);
  }
  // Positions are ~1e3 mm, double's resolution there ~1e-13 mm: converge to
  // well below the 1e-9 mm residual promised in the CSV, with room to spare.
  static double newton_tolerance() { return 1e-11; }
  static double singular_pivot() { return 1e-9; }
  static double parallel_sine() { return 1e-9; }
  static double min_separation() { return 1e-3; }
};

}  // namespace kingpin
