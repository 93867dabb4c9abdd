// Square root and trigonometry for Fixed (Q39.24), integer-only and
// bounded, and kingpin::Math<Fixed> so the kinematics templates run on it.
//
// Worst errors, measured against the C library over the whole input range
// by tests/unit/fixed_math_test.cpp:
//   sqrt       within 0.5 LSB (correctly rounded) for every input
//   atan2_deg  within 2 LSB (1.2e-7 deg) for every direction and magnitude
//   asin_deg   within 2 LSB of asin of the exact input, for every input
//   sin_cos_deg within 2 LSB for |angle| <= 90 deg
#pragma once

#include "fixed/fixed.hpp"
#include "kinematics/number_traits.hpp"

namespace kingpin::fixed {

// sqrt(a) rounded to nearest; 0 for a <= 0.
Fixed sqrt(Fixed a);

// atan2(y, x) in degrees, (-180, 180]; 0 for (0, 0). CORDIC, 31 rotations
// and a division for what is left.
Fixed atan2_deg(Fixed y, Fixed x);

// asin(s) in degrees for s clamped to [-1, 1].
Fixed asin_deg(Fixed s);

// sin and cos of an angle in degrees, |a| <= 90 (beyond, as at +-90: the
// camber and toe it is for are far inside): Taylor series to x^11 and x^12
// in Q30 integers; within 2 LSB of the C library
// (tests/unit/fixed_math_test.cpp).
void sin_cos_deg(Fixed deg, Fixed& sine, Fixed& cosine);

}  // namespace kingpin::fixed

namespace kingpin {

template <>
struct Math<fixed::Fixed> {
  using F = fixed::Fixed;
  static constexpr F from_int(int n) { return F::from_int(n); }
  static constexpr F from_ratio(int num, int den) { return F::from_ratio(num, den); }
  static F sqrt(F a) { return fixed::sqrt(a); }
  static constexpr F abs(F a) { return a < F() ? -a : a; }
  static F atan2_deg(F y, F x) { return fixed::atan2_deg(y, x); }
  static F asin_deg(F s) { return fixed::asin_deg(s); }
  static void sin_cos_deg(F a, F& s, F& c) { fixed::sin_cos_deg(a, s, c); }
  // Positions move in 6e-8 mm quanta and a distance residual then in about
  // the same: 16 quanta (1e-6 mm) is a few times the floor.
  static constexpr F newton_tolerance() { return F::from_raw(16); }
  static constexpr F singular_pivot() { return F::from_raw(17); }     // ~1e-6
  static constexpr F parallel_sine() { return F::from_raw(1678); }    // ~1e-4
  static constexpr F min_separation() { return F::from_raw(16777); }  // ~1e-3 mm
};

template <>
struct Half<fixed::Fixed> {
  static constexpr fixed::Fixed of(fixed::Fixed x) { return half(x); }
};

}  // namespace kingpin
