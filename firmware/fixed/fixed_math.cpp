#include "fixed/fixed_math.hpp"

#include <stdint.h>

#include "fixed/wide_int.hpp"

namespace kingpin::fixed {
namespace {

// atan(2^-i) in units of 2^-60 rad, i = 0..30, rounded from 60-digit
// decimal arithmetic (Machin's formula for atan(1)); tests check atan2_deg
// against the C library. atan2_deg() rotates by these and divides for the
// rest.
constexpr int kCordicRotations = 31;
constexpr int64_t kAtanTable[kCordicRotations] = {
    905502432259640355LL, 534549298976576474LL, 282441168888798124LL, 143371547418228444LL,
    71963988336308046LL,  36017075762092179LL,  18012932708689205LL,  9007016009513623LL,
    4503576721087964LL,   2251796950380271LL,   1125899548928887LL,   562949908682076LL,
    281474971118251LL,    140737487656277LL,    70368744090283LL,     35184372077909LL,
    17592186043051LL,     8796093022037LL,      4398046511083LL,      2199023255549LL,
    1099511627776LL,      549755813888LL,       274877906944LL,       137438953472LL,
    68719476736LL,        34359738368LL,        17179869184LL,        8589934592LL,
    4294967296LL,         2147483648LL,         1073741824LL,
};
constexpr int64_t kHalfPi = 1811004864519280711LL;       // pi/2 * 2^60
constexpr uint64_t kDegPerRad = 8257192040480628450ULL;  // 180/pi * 2^57

// Arithmetic shift right, defined for negative values on every compiler
// (floor division by 2^s).
constexpr int64_t asr(int64_t v, int s) {
  return v >= 0 ? static_cast<int64_t>(static_cast<uint64_t>(v) >> s)
                : -static_cast<int64_t>(((uint64_t{0} - static_cast<uint64_t>(v)) - 1u) >> s) - 1;
}

// An angle in 2^-60 rad to degrees in Q39.24, rounded to nearest.
Fixed degrees(int64_t angle) {
  // deg * 2^24 = angle * (180/pi * 2^57) / 2^93
  const U128 p = mul_wide(magnitude(angle), kDegPerRad);
  const uint64_t whole = p.hi >> 29;
  const uint64_t half = (p.hi >> 28) & 1u;
  const int64_t deg = static_cast<int64_t>(whole + half);
  return Fixed::from_raw(angle < 0 ? -deg : deg);
}

}  // namespace

Fixed sqrt(Fixed a) {
  if (!(a > Fixed())) return Fixed();
  // sqrt(raw / 2^24) * 2^24 = sqrt(raw * 2^24)
  const U128 n = shift_left(static_cast<uint64_t>(a.raw()), Fixed::kFractionBits);
  uint64_t r = isqrt_wide(n);
  // Round to nearest: n - r^2 (< 2r + 1, so the low word suffices) > r.
  const uint64_t excess = n.lo - mul_wide(r, r).lo;
  if (excess > r) ++r;
  return Fixed::from_raw(static_cast<int64_t>(r));
}

Fixed atan2_deg(Fixed yf, Fixed xf) {
  int64_t x = xf.raw();
  int64_t y = yf.raw();
  if (x == 0 && y == 0) return Fixed();
  // Into the right half-plane, where CORDIC converges.
  int64_t angle = 0;
  if (x < 0) {
    const int64_t t = x;
    if (y >= 0) {
      x = y;
      y = -t;
      angle = kHalfPi;
    } else {
      x = -y;
      y = t;
      angle = -kHalfPi;
    }
  }
  // Scale so max(|x|, |y|) lies in [2^59, 2^60): full precision, and the
  // CORDIC gain (1.65) times sqrt(2) still fits 63 bits. One shift by the
  // distance of the larger's top bit from bit 59 does it, or nearly (a
  // negative value floors away from zero, so one more right shift may be
  // due); the loops finish the job, exactly as shifting one bit at a time.
  const int top = bit_length(magnitude(x) > magnitude(y) ? magnitude(x) : magnitude(y));
  if (top < 60) {
    x = static_cast<int64_t>(static_cast<uint64_t>(x) << (60 - top));
    y = static_cast<int64_t>(static_cast<uint64_t>(y) << (60 - top));
  } else if (top > 60) {
    x = asr(x, top - 60);
    y = asr(y, top - 60);
  }
  for (int i = 0;
       i < 62 && magnitude(x) < (uint64_t{1} << 59) && magnitude(y) < (uint64_t{1} << 59); ++i) {
    x = static_cast<int64_t>(static_cast<uint64_t>(x) << 1);
    y = static_cast<int64_t>(static_cast<uint64_t>(y) << 1);
  }
  for (int i = 0;
       i < 62 && (magnitude(x) >= (uint64_t{1} << 60) || magnitude(y) >= (uint64_t{1} << 60));
       ++i) {
    x = asr(x, 1);
    y = asr(y, 1);
  }
  // Vectoring: rotate (x, y) onto the +X axis, summing the rotations.
  for (int i = 0; i < kCordicRotations; ++i) {
    const int64_t dx = asr(y, i);
    const int64_t dy = asr(x, i);
    if (y > 0) {
      x += dx;
      y -= dy;
      angle += kAtanTable[i];
    } else {
      x -= dx;
      y += dy;
      angle -= kAtanTable[i];
    }
  }
  // What is left, |atan(y / x)| <= atan(2^-30), is y / x itself to within
  // (y / x)^3 / 3 < 2^-91 rad: one division instead of 31 more rotations.
  // x has grown to [2^59, 2^61) and |y| < 2^31; y 2^28 / (x / 2^32) is
  // y / x in units of 2^-60 rad, off by under 2^-28 of itself (< 8 units,
  // against a result LSB, 2^-24 deg, of 2^30 units).
  const uint64_t num = magnitude(y) << 28;
  const uint64_t den = static_cast<uint64_t>(x) >> 32;
  const int64_t rest = static_cast<int64_t>((num + den / 2) / den);
  angle += y < 0 ? -rest : rest;
  // atan2(0-, x<0) comes out as -180: the range is (-180, 180].
  Fixed deg = degrees(angle);
  if (deg == Fixed::from_int(-180)) deg = Fixed::from_int(180);
  return deg;
}

Fixed asin_deg(Fixed s) {
  // asin(s) = atan2(s, sqrt(1 - s^2)), with the cosine formed from the exact
  // integer 2^48 - r^2 (r = raw s) scaled by 2^40 before its square root:
  // in Q24 it would lose up to half a quantum, ~28|s| quanta of angle.
  int64_t r = s.raw();
  if (r > Fixed::kOne) r = Fixed::kOne;
  if (r < -Fixed::kOne) r = -Fixed::kOne;
  const uint64_t m = magnitude(r);
  const uint64_t one_minus = (uint64_t{1} << 48) - m * m;         // (1 - s^2) * 2^48
  const uint64_t cosine = isqrt_wide(shift_left(one_minus, 40));  // * 2^44
  const int64_t sine = r * (int64_t{1} << 20);                    // * 2^44
  return atan2_deg(Fixed::from_raw(sine), Fixed::from_raw(static_cast<int64_t>(cosine)));
}

namespace {

constexpr uint64_t kQ30 = uint64_t{1} << 30;

// a * b / 2^30 rounded to nearest, a, b < 2^31.5.
[[gnu::noinline]] uint64_t mul_q30(uint64_t a, uint64_t b) { return (a * b + (kQ30 >> 1)) >> 30; }

// 1 / (2k (2k + 1)) and 1 / ((2k + 1)(2k + 2)), k = 5 .. 1, in Q30: the
// factors of the nested Taylor series
//   sin x = x (1 - x^2/6 (1 - x^2/20 (... (1 - x^2/110))))
//   cos x = 1 - x^2/2 (1 - x^2/12 (... (1 - x^2/132)))
// each bracket in (0, 1] for |x| <= pi/2, so all of it unsigned.
constexpr uint32_t kSinFactors[5] = {9761289, 14913081, 25565282, 53687091, 178956971};
constexpr uint32_t kCosFactors[5] = {8134408, 11930465, 19173961, 35791394, 89478485};
constexpr uint64_t kRadPerDegQ32 = 74961321;  // pi/180 * 2^32

// The bracket of a nested series in x^2 (Q30) with five factors.
uint64_t nested(uint64_t x2, const uint32_t (&factor)[5]) {
  uint64_t r = kQ30;
  for (uint32_t f : factor) r = kQ30 - mul_q30(mul_q30(x2, r), f);
  return r;
}

Fixed q30_to_fixed(uint64_t v, bool negative) {  // rounded to Q24
  const int64_t m = static_cast<int64_t>((v + 32u) >> 6);
  return Fixed::from_raw(negative ? -m : m);
}

}  // namespace

void sin_cos_deg(Fixed deg, Fixed& sine, Fixed& cosine) {
  // Clamped to [-90, 90]; sin is odd and cos even, so the series run on |a|.
  const uint64_t quarter = uint64_t{90} * Fixed::kOne;
  uint64_t a = magnitude(deg.raw());
  if (a > quarter) a = quarter;
  const uint64_t x = (a * kRadPerDegQ32 + (uint64_t{1} << 25)) >> 26;  // rad, Q30
  const uint64_t x2 = mul_q30(x, x);
  sine = q30_to_fixed(mul_q30(x, nested(x2, kSinFactors)), deg.raw() < 0);
  const uint64_t drop =
      (mul_q30(x2, nested(x2, kCosFactors)) + 1) >> 1;  // 1 - cos, may round past 1 at 90
  cosine = q30_to_fixed(drop >= kQ30 ? 0 : kQ30 - drop, false);
}

}  // namespace kingpin::fixed
