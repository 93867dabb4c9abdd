// kingpin's fixed-point number: Q39.24 in a signed 64-bit integer.
//
//   value = raw / 2^24     resolution 2^-24 ~ 6.0e-8 (mm, degrees, or unitless)
//   range  +-2^39 ~ +-5.5e11
//
// Chosen for the kinematics: squared distances (up to ~1e7 mm^2) and
// cross products of millimetre vectors (~1e5 mm^2, their squares ~1e10) fit
// with room, while 6e-8 mm resolution keeps the Newton residual floor far
// below the 0.01 mm / 0.002 deg accuracy budget.
//
// Products and quotients are formed exactly in 128 bits (wide_int.hpp) and
// rounded to nearest, ties away from zero. A result beyond the range
// saturates to +-max (the solver then fails to converge and says so); it
// never wraps. Division by zero saturates by the dividend's sign.
#pragma once

#include <stdint.h>

#include "fixed/wide_int.hpp"

namespace kingpin::fixed {

class Fixed {
 public:
  static constexpr int kFractionBits = 24;
  static constexpr int64_t kOne = int64_t{1} << kFractionBits;
  static constexpr int64_t kMaxRaw = INT64_MAX;
  static constexpr int64_t kMinRaw = -INT64_MAX;  // symmetric: negation is exact

  constexpr Fixed() : raw_(0) {}
  static constexpr Fixed from_raw(int64_t raw) { return Fixed(raw < kMinRaw ? kMinRaw : raw); }
  static constexpr Fixed from_int(int n) { return Fixed(static_cast<int64_t>(n) * kOne); }
  // num/den rounded to nearest; den != 0.
  static constexpr Fixed from_ratio(int num, int den) {
    return from_int(num) / from_int(den);
  }
  constexpr int64_t raw() const { return raw_; }

  friend constexpr Fixed operator+(Fixed a, Fixed b) { return saturate_sum(a.raw_, b.raw_); }
  friend constexpr Fixed operator-(Fixed a, Fixed b) { return saturate_sum(a.raw_, -b.raw_); }
  friend constexpr Fixed operator-(Fixed a) { return Fixed(-a.raw_); }
  friend constexpr Fixed operator*(Fixed a, Fixed b) {
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    const U128 p = mul_wide(magnitude(a.raw_), magnitude(b.raw_));
    const U128 rounded = shift_right(add(p, uint64_t{1} << (kFractionBits - 1)), kFractionBits);
    return signed_result(rounded.hi != 0, rounded.lo, negative);
  }
  friend constexpr Fixed operator/(Fixed a, Fixed b) {
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    if (b.raw_ == 0) return Fixed(a.raw_ < 0 ? kMinRaw : kMaxRaw);
    const uint64_t d = magnitude(b.raw_);
    const uint64_t n = magnitude(a.raw_);
    uint64_t rem = 0;
    bool overflow = false;
    uint64_t q = 0;
    if (n < (uint64_t{1} << (63 - kFractionBits))) {
      // The shifted dividend fits 64 bits: one native (or libgcc) division,
      // the same exact quotient as the long division below.
      q = (n << kFractionBits) / d;
      rem = (n << kFractionBits) % d;
    } else {
      q = div_wide(shift_left(n, kFractionBits), d, rem, overflow);
    }
    if (rem >= d - rem && q != UINT64_MAX) ++q;  // round half away from zero
    return signed_result(overflow, q, negative);
  }

  // a / 2, rounded as operator/ rounds it (to nearest, ties away from
  // zero), by a shift: the solver halves every distance residual.
  friend constexpr Fixed half(Fixed a) {
    const int64_t m = static_cast<int64_t>((magnitude(a.raw_) + 1u) >> 1);
    return Fixed(a.raw_ < 0 ? -m : m);
  }

  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }
  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }

 private:
  constexpr explicit Fixed(int64_t raw) : raw_(raw) {}

  static constexpr uint64_t magnitude(int64_t v) {
    return v < 0 ? uint64_t{0} - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
  }
  // The signed value of magnitude m, saturated when it does not fit.
  static constexpr Fixed signed_result(bool too_big, uint64_t m, bool negative) {
    if (too_big || m > static_cast<uint64_t>(kMaxRaw))
      return Fixed(negative ? kMinRaw : kMaxRaw);
    const int64_t v = static_cast<int64_t>(m);
    return Fixed(negative ? -v : v);
  }
  static constexpr Fixed saturate_sum(int64_t a, int64_t b) {
    if (b > 0 && a > kMaxRaw - b) return Fixed(kMaxRaw);
    if (b < 0 && a < kMinRaw - b) return Fixed(kMinRaw);
    return Fixed(a + b);
  }

  int64_t raw_;
};

}  // namespace kingpin::fixed
