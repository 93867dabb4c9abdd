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
  static constexpr Fixed from_ratio(int num, int den) { return from_int(num) / from_int(den); }
  constexpr int64_t raw() const { return raw_; }

  // The small operators are always inlined: a 32-bit target would
  // otherwise call them with their operands and result in memory, which
  // costs more than the operation (the solver spends most of its time here).
  [[gnu::always_inline]] friend constexpr Fixed operator+(Fixed a, Fixed b) {
    return Fixed(saturate_sum(a.raw_, b.raw_));
  }
  [[gnu::always_inline]] friend constexpr Fixed operator-(Fixed a, Fixed b) {
    return Fixed(saturate_sum(a.raw_, -b.raw_));
  }
  [[gnu::always_inline]] friend constexpr Fixed operator-(Fixed a) { return Fixed(-a.raw_); }
  [[gnu::always_inline]] friend constexpr Fixed operator*(Fixed a, Fixed b) {
    return Fixed(multiply(a.raw_, b.raw_));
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

  // a b / 2^24 rounded to nearest, ties away from zero, saturated. The
  // product of the magnitudes is formed from as few 32 x 32 -> 64-bit
  // products as their sizes need (one when both are below 2^32, i.e. |v| <
  // 256, two when one is), since a Cortex-M has nothing wider; every path
  // is the same exact product, so the results do not depend on the path.
  // Raw int64s in and out, so a 32-bit target passes them in registers.
  static constexpr int64_t multiply(int64_t a, int64_t b) {
    const bool negative = (a < 0) != (b < 0);
    uint64_t m = magnitude(a);
    uint64_t n = magnitude(b);
    constexpr uint64_t kHalf = uint64_t{1} << (kFractionBits - 1);
    constexpr uint64_t kLow = 0xFFFFFFFFu;
    uint64_t q = 0;  // the rounded magnitude
    if (n > kLow) {  // keep the larger in m
      const uint64_t t = m;
      m = n;
      n = t;
    }
    if (n > kLow) {  // both need 64 bits: the full 128-bit product
      const U128 p = mul_wide(m, n);
      const U128 rounded = shift_right(add(p, kHalf), kFractionBits);
      if (rounded.hi != 0) return saturated(negative);
      q = rounded.lo;
    } else if (m > kLow) {  // m n = hi 2^32 + lo (96 bits), n < 2^32
      const uint64_t lo = low_product(m, n);
      const uint64_t hi = low_product(m >> 32, n) + (lo >> 32);  // < 2^64
      // 2^32 is a multiple of 2^24: the rounding only sees the low word.
      if (hi >= uint64_t{1} << (64 - 1 - (32 - kFractionBits))) return saturated(negative);
      q = (hi << (32 - kFractionBits)) + (((lo & kLow) + kHalf) >> kFractionBits);
    } else {  // both below 2^32: one product, < 2^64 - 2^33, and no overflow
      q = (low_product(m, n) + kHalf) >> kFractionBits;
    }
    if (q > static_cast<uint64_t>(kMaxRaw)) return saturated(negative);
    return negative ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
  }
  // The product of the low 32 bits of a and b (one 32 x 32 -> 64 multiply).
  static constexpr uint64_t low_product(uint64_t a, uint64_t b) {
    return uint64_t{static_cast<uint32_t>(a)} * static_cast<uint32_t>(b);
  }
  static constexpr int64_t saturated(bool negative) { return negative ? kMinRaw : kMaxRaw; }

  // The signed value of magnitude m, saturated when it does not fit.
  static constexpr Fixed signed_result(bool too_big, uint64_t m, bool negative) {
    if (too_big || m > static_cast<uint64_t>(kMaxRaw)) return Fixed(negative ? kMinRaw : kMaxRaw);
    const int64_t v = static_cast<int64_t>(m);
    return Fixed(negative ? -v : v);
  }
  // a + b for a, b in [kMinRaw, kMaxRaw], saturated to that range: the
  // wrapped sum, replaced when it overflowed (its sign differs from both
  // operands') or landed on INT64_MIN, just below the range.
  [[gnu::always_inline]] static constexpr int64_t saturate_sum(int64_t a, int64_t b) {
    const int64_t s = static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
    if (((a ^ s) & (b ^ s)) < 0) return a < 0 ? kMinRaw : kMaxRaw;
    return s < kMinRaw ? kMinRaw : s;
  }

  int64_t raw_;
};

}  // namespace kingpin::fixed
