// sqrt, atan2_deg and asin_deg of Fixed (Q39.24) against exact integer
// arithmetic and the C library in long double (64-bit mantissa: its own
// error is ~1e-9 LSB here), over the whole input range. Errors are in LSB
// of the result, 2^-24 (units or degrees).
#include <math.h>
#include <stdint.h>

#include <initializer_list>
#include <string>

#include "fixed/fixed.hpp"
#include "fixed/fixed_math.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::Rng;
using fixed_helpers::Uint128;
using kingpin::fixed::Fixed;

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kDegPerRad = 180.0L / kPi;
constexpr long double kScale = 16777216.0L;  // 2^24: LSB per unit
constexpr long double kFullTurn = 360.0L * kScale;
constexpr int64_t kHalfTurnRaw = int64_t{180} << 24;

Fixed raw(int64_t r) { return Fixed::from_raw(r); }

void print_worst(const std::string& line) { UT_PRINT(line.c_str()); }

std::string num(long double v) {
  char buf[64];
  snprintf(buf, sizeof buf, "%.6Lg", v);
  return buf;
}

// --- sqrt -------------------------------------------------------------------

// sqrt(raw / 2^24) in LSB is sqrt(n) for n = raw * 2^24. r is n's square
// root rounded to nearest exactly when (2r - 1)^2 < 4n < (2r + 1)^2 (4n is
// even and (2r +- 1)^2 odd, so there are no ties).
struct SqrtStats {
  long double worst_lsb = 0.0L;
  int64_t worst_at = 0;
};

void check_sqrt(int64_t a, SqrtStats& stats) {
  const int64_t r = kingpin::fixed::sqrt(raw(a)).raw();
  if (r <= 0) FAIL(("sqrt(raw " + std::to_string(a) + ") = raw " + std::to_string(r)).c_str());
  const Uint128 four_n = static_cast<Uint128>(a) << 26;
  const Uint128 lo = static_cast<Uint128>(2 * r - 1) * static_cast<Uint128>(2 * r - 1);
  const Uint128 hi = static_cast<Uint128>(2 * r + 1) * static_cast<Uint128>(2 * r + 1);
  // And the C library's opinion.
  const long double exact = sqrtl(static_cast<long double>(a) * kScale);
  const long double e = fabsl(static_cast<long double>(r) - exact);
  if (!(lo < four_n && four_n < hi) || !(e <= 0.5L + 1e-6L))
    FAIL(("sqrt(raw " + std::to_string(a) + ") = raw " + std::to_string(r) +
          ": not correctly rounded, " + num(e) + " LSB from sqrtl")
             .c_str());
  if (e > stats.worst_lsb) {
    stats.worst_lsb = e;
    stats.worst_at = a;
  }
}

// --- atan2 ------------------------------------------------------------------

// d reduced to (-half turn, half turn]: an angle difference.
long double wrap(long double d) {
  while (d > kFullTurn / 2) d -= kFullTurn;
  while (d <= -kFullTurn / 2) d += kFullTurn;
  return d;
}

struct AngleStats {
  long double worst_lsb = 0.0L;  // against atan2 of the exact (raw) inputs
  int64_t worst_x = 0, worst_y = 0;
  long double worst_large_lsb = 0.0L;           // both |x|, |y| >= 2^10 LSB
  long double worst_quantised_excess = -1e30L;  // against the intended angle: error - allowed
};

// atan2_deg(y, x) for raw inputs, against atan2l of the same raws; returns
// the error in LSB (wrapped: 180 and -180 are the same direction).
long double check_atan2(int64_t y, int64_t x, AngleStats& stats) {
  const int64_t got = kingpin::fixed::atan2_deg(raw(y), raw(x)).raw();
  const long double exact =
      atan2l(static_cast<long double>(y), static_cast<long double>(x)) * kDegPerRad * kScale;
  const long double e = fabsl(wrap(static_cast<long double>(got) - exact));
  if (!(got > -kHalfTurnRaw && got <= kHalfTurnRaw) || !(e <= 2.0L))
    FAIL(("atan2_deg(raw " + std::to_string(y) + ", raw " + std::to_string(x) + ") = raw " +
          std::to_string(got) + ": " + num(e) + " LSB from atan2l, or out of (-180, 180]")
             .c_str());
  if (e > stats.worst_lsb) {
    stats.worst_lsb = e;
    stats.worst_x = x;
    stats.worst_y = y;
  }
  const uint64_t big = uint64_t{1} << 10;
  const uint64_t ax = x < 0 ? uint64_t{0} - static_cast<uint64_t>(x) : static_cast<uint64_t>(x);
  const uint64_t ay = y < 0 ? uint64_t{0} - static_cast<uint64_t>(y) : static_cast<uint64_t>(y);
  if (ax >= big && ay >= big && e > stats.worst_large_lsb) stats.worst_large_lsb = e;
  return static_cast<long double>(got);
}

// The direction theta (degrees) at radius m (LSB), rounded to raws: the
// result must be within 2 LSB of atan2 of the rounded inputs (above) and,
// against theta itself, within 2 LSB plus the rounding's worth: a point
// moved by at most sqrt(2)/2 LSB turns by at most asin(sqrt(2)/2 / m).
void check_direction(long double theta_deg, long double m, AngleStats& stats) {
  const long double t = theta_deg / kDegPerRad;
  const int64_t x = llroundl(m * cosl(t));
  const int64_t y = llroundl(m * sinl(t));
  if (x == 0 && y == 0) return;  // below one LSB: no direction left
  const long double got = check_atan2(y, x, stats);
  const long double q = 0.70710678118654752440L / m;
  const long double allowed =
      2.0L + (q >= 1.0L ? 180.0L : asinl(q)) * kDegPerRad * kScale * (1.0L + 1e-9L);
  const long double e = fabsl(wrap(got - theta_deg * kScale));
  if (!(e <= allowed))
    FAIL(("direction " + num(theta_deg) + " deg at radius " + num(m) + " LSB: " + num(e) +
          " LSB off, allowed " + num(allowed))
             .c_str());
  stats.worst_quantised_excess = fmaxl(stats.worst_quantised_excess, e - allowed);
}

// Radii in LSB from a few quanta to 5e11 units (near the top of the range).
const long double kRadii[] = {1.0L,          2.0L,           3.0L,          5.0L,   10.0L,
                              100.0L,        1024.0L,        65536.0L,      kScale, 1000 * kScale,
                              1e6L * kScale, 1e10L * kScale, 5e11L * kScale};
constexpr int kRadiusCount = sizeof kRadii / sizeof kRadii[0];

// --- asin -------------------------------------------------------------------

// asin_deg computes atan2(s, sqrt(1 - s*s)); its error is that of the
// fixed-point c = sqrt(1 - s*s), turned into angle by d angle/dc = -s:
//   s*s rounded (at most 1/2 LSB, and at most k^2/2^24 LSB for s = 1 - k
//   LSB), which moves c by at most that / (2c);
//   c itself rounded by 1/2 LSB;
//   and atan2's own error.
// In result LSB (degrees): 57.3 |s| (1/2 + e_sq / (2c)) + atan2's.
long double asin_error_model(int64_t r) {
  const long double s = fabsl(static_cast<long double>(r)) / kScale;
  const long double k = kScale - fabsl(static_cast<long double>(r));  // LSB below 1
  const long double e_sq = fminl(0.5L, k * k / kScale);
  const long double c = sqrtl(1.0L - s * s);
  const long double from_c = c > 0.0L ? 0.5L + e_sq / (2.0L * c) : 0.5L;
  return kDegPerRad * s * from_c + 2.0L;
}

struct AsinStats {
  long double worst_lsb = 0.0L;
  int64_t worst_at = 0;
  long double worst_small_lsb = 0.0L;  // |s| <= 1/32
  long double worst_mid_lsb = 0.0L;    // |s| <= 0.9
};

void check_asin(int64_t r, AsinStats& stats) {
  const int64_t got = kingpin::fixed::asin_deg(raw(r)).raw();
  const long double s = static_cast<long double>(r) / kScale;
  const long double exact = asinl(s) * kDegPerRad * kScale;
  const long double e = fabsl(static_cast<long double>(got) - exact);
  const long double allowed = asin_error_model(r);
  const bool small = fabsl(s) <= 1.0L / 32;
  if (!(e <= allowed) || (small && !(e <= 2.0L)))
    FAIL(("asin_deg(raw " + std::to_string(r) + "): " + num(e) +
          " LSB from asinl; allowed 2 for |s| <= 1/32, else by the model " + num(allowed))
             .c_str());
  if (small) stats.worst_small_lsb = fmaxl(stats.worst_small_lsb, e);
  if (fabsl(s) <= 0.9L) stats.worst_mid_lsb = fmaxl(stats.worst_mid_lsb, e);
  if (e > stats.worst_lsb) {
    stats.worst_lsb = e;
    stats.worst_at = r;
  }
}

// The sample of s: every raw within `window` of 0 and of +-1, and an even
// stride over the rest.
template <typename F>
void for_asin_inputs(F f) {
  const int64_t one = Fixed::kOne;
  const int64_t window = fixed_helpers::samples(20000, 2000);
  const int64_t stride = fixed_helpers::kSanitized ? 997 : 97;
  for (int64_t r = -window; r <= window; ++r) f(r);
  for (int64_t k = 0; k <= window; ++k) {
    f(one - k);
    f(-one + k);
  }
  for (int64_t r = -one + window; r < one - window; r += stride) f(r);
}

}  // namespace

TEST_GROUP(FixedMath){};

TEST(FixedMath, SqrtCorrectlyRoundedOverTheWholeRange) {
  SqrtStats stats;
  // Log-spaced: 64 points per octave from 1 LSB to the top of the range,
  // and each power of two and its neighbours.
  const int per_octave = fixed_helpers::kSanitized ? 16 : 64;
  for (int b = 0; b < 63; ++b) {
    const int64_t base = int64_t{1} << b;
    check_sqrt(base, stats);
    if (base > 1) check_sqrt(base - 1, stats);
    check_sqrt(base + 1, stats);
    for (int k = 1; k < per_octave; ++k) {
      const int64_t step = base / per_octave;
      if (step > 0) check_sqrt(base + k * step, stats);
    }
  }
  check_sqrt(Fixed::kMaxRaw, stats);
  check_sqrt(Fixed::kMaxRaw - 1, stats);
  Rng rng(0x5C0A7001);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) {
    int64_t a = rng.signed_log_uniform();
    if (a < 0) a = -a;
    if (a == 0) a = 1;
    check_sqrt(a, stats);
  }
  print_worst("sqrt: worst " + num(stats.worst_lsb) + " LSB from sqrtl (raw " +
              std::to_string(stats.worst_at) + ")");
}

TEST(FixedMath, SqrtExactCases) {
  LONGLONGS_EQUAL(0, kingpin::fixed::sqrt(Fixed()).raw());
  LONGLONGS_EQUAL(0, kingpin::fixed::sqrt(Fixed::from_int(-4)).raw());
  LONGLONGS_EQUAL(0, kingpin::fixed::sqrt(raw(Fixed::kMinRaw)).raw());
  for (int k = 1; k <= 700000; k += 997)
    LONGLONGS_EQUAL(Fixed::from_int(k).raw(),
                    kingpin::fixed::sqrt(Fixed::from_int(k) * Fixed::from_int(k)).raw());
  LONGLONGS_EQUAL(4096, kingpin::fixed::sqrt(raw(1)).raw());  // sqrt(2^-24) = 2^-12
  LONGLONGS_EQUAL(Fixed::kOne / 2, kingpin::fixed::sqrt(Fixed::from_ratio(1, 4)).raw());
}

TEST(FixedMath, Atan2AllDirectionsAndMagnitudes) {
  AngleStats stats;
  const int n = fixed_helpers::samples(100000, 4000) / 4 * 4;  // the axes fall on samples
  for (int k = 0; k <= n; ++k) {
    const long double theta = -180.0L + 360.0L * k / n;
    check_direction(theta, kRadii[k % kRadiusCount], stats);
    if (k % 4 == 0) check_direction(theta, kRadii[(k / 4) % kRadiusCount], stats);
  }
  // Every radius at a coarser set of directions, and just either side of
  // the axes and of +-180.
  const int coarse = fixed_helpers::samples(3600, 360);
  for (int r = 0; r < kRadiusCount; ++r) {
    for (int k = 0; k < coarse; ++k)
      check_direction(-180.0L + 360.0L * k / coarse, kRadii[r], stats);
    for (int axis = -2; axis <= 2; ++axis)
      for (long double d : {-1e-7L, -1e-9L, 0.0L, 1e-9L, 1e-7L})
        check_direction(90.0L * axis + d, kRadii[r], stats);
  }
  // Random raw pairs: independent magnitudes, so every aspect ratio.
  Rng rng(0xA7A02001);
  const int m = fixed_helpers::samples(100000);
  for (int i = 0; i < m; ++i) {
    const int64_t x = rng.signed_log_uniform();
    const int64_t y = rng.signed_log_uniform();
    if (x != 0 || y != 0) check_atan2(y, x, stats);
  }
  print_worst("atan2_deg: worst " + num(stats.worst_lsb) + " LSB from atan2l (y raw " +
              std::to_string(stats.worst_y) + ", x raw " + std::to_string(stats.worst_x) +
              "); with |x|, |y| >= 2^10 LSB: " + num(stats.worst_large_lsb) +
              " LSB; against the intended direction, worst margin left " +
              num(-stats.worst_quantised_excess) + " LSB");
}

TEST(FixedMath, Atan2Axes) {
  const Fixed one = Fixed::from_int(1), zero = Fixed();
  const int64_t deg = Fixed::kOne;
  LONGLONGS_EQUAL(0, kingpin::fixed::atan2_deg(zero, zero).raw());
  LONGLONGS_EQUAL(0, kingpin::fixed::atan2_deg(zero, one).raw());
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::atan2_deg(one, zero).raw());
  LONGLONGS_EQUAL(-90 * deg, kingpin::fixed::atan2_deg(-one, zero).raw());
  LONGLONGS_EQUAL(180 * deg, kingpin::fixed::atan2_deg(zero, -one).raw());
  LONGLONGS_EQUAL(45 * deg, kingpin::fixed::atan2_deg(one, one).raw());
  LONGLONGS_EQUAL(-135 * deg, kingpin::fixed::atan2_deg(-one, -one).raw());
  LONGLONGS_EQUAL(180 * deg, kingpin::fixed::atan2_deg(zero, raw(-1)).raw());
  LONGLONGS_EQUAL(180 * deg, kingpin::fixed::atan2_deg(zero, raw(Fixed::kMinRaw)).raw());
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::atan2_deg(raw(Fixed::kMaxRaw), zero).raw());
  LONGLONGS_EQUAL(0, kingpin::fixed::atan2_deg(zero, raw(1)).raw());
  // Just below the negative X axis the exact angle, -180 + 4e-11 deg,
  // rounds to -180, which the range (-180, 180] spells +180.
  LONGLONGS_EQUAL(180 * deg, kingpin::fixed::atan2_deg(raw(-1), raw(-(int64_t{1} << 40))).raw());
  // 1 LSB above -180 (57.3 x 2^24 to one: an angle of 2^-24 deg).
  LONGLONGS_EQUAL(-180 * deg + 1, kingpin::fixed::atan2_deg(raw(-1), raw(-961263668)).raw());
}

TEST(FixedMath, AsinOverTheWholeDomain) {
  AsinStats stats;
  for_asin_inputs([&](int64_t r) { check_asin(r, stats); });
  print_worst("asin_deg: worst " + num(stats.worst_lsb) +
              " LSB from asinl (s = " + num(static_cast<long double>(stats.worst_at) / kScale) +
              "); |s| <= 1/32: " + num(stats.worst_small_lsb) +
              " LSB; |s| <= 0.9: " + num(stats.worst_mid_lsb) + " LSB");
}

TEST(FixedMath, AsinEndsAndClamp) {
  const int64_t deg = Fixed::kOne;
  LONGLONGS_EQUAL(0, kingpin::fixed::asin_deg(Fixed()).raw());
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::asin_deg(Fixed::from_int(1)).raw());
  LONGLONGS_EQUAL(-90 * deg, kingpin::fixed::asin_deg(Fixed::from_int(-1)).raw());
  // s clamped to [-1, 1].
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::asin_deg(raw(Fixed::kOne + 1)).raw());
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::asin_deg(Fixed::from_int(7)).raw());
  LONGLONGS_EQUAL(90 * deg, kingpin::fixed::asin_deg(raw(Fixed::kMaxRaw)).raw());
  LONGLONGS_EQUAL(-90 * deg, kingpin::fixed::asin_deg(raw(-Fixed::kOne - 1)).raw());
  LONGLONGS_EQUAL(-90 * deg, kingpin::fixed::asin_deg(raw(Fixed::kMinRaw)).raw());
  // asin(1/2) = 30 deg; asin(-1/2) = -30.
  const long double e30 = fabsl(
      static_cast<long double>(kingpin::fixed::asin_deg(Fixed::from_ratio(1, 2)).raw() - 30 * deg));
  CHECK(e30 <= asin_error_model(Fixed::kOne / 2));
}

// fixed_math.hpp claims asin_deg within 2 LSB of asin of the exact input.
// (A cosine formed in Q24 missed this by ~4.6 LSB at |s| = 0.1, ~34 at 0.7,
// ~125 at 0.99: each half quantum of it is 57.3 |s| / 2 result quanta.)
TEST(FixedMath, AsinWithinTwoLsbAwayFromOne) {
  for_asin_inputs([&](int64_t r) {
    const long double s = static_cast<long double>(r) / kScale;
    if (fabsl(s) > 0.99L) return;
    const int64_t got = kingpin::fixed::asin_deg(raw(r)).raw();
    const long double e = fabsl(static_cast<long double>(got) - asinl(s) * kDegPerRad * kScale);
    if (!(e <= 2.0L)) FAIL(("asin_deg(raw " + std::to_string(r) + "): " + num(e) + " LSB").c_str());
  });
}

// sin_cos_deg against the C library's sinl/cosl of the exact (raw) input,
// over +-90 deg densely and at the edges; beyond, the value at +-90.
TEST_GROUP(FixedSinCos){};

TEST(FixedSinCos, WithinTwoLsbOfTheCLibraryOverPlusMinus90) {
  using kingpin::fixed::Fixed;
  const long double lsb = 1.0L / static_cast<long double>(Fixed::kOne);
  const long double rad = 3.14159265358979323846264338327950288L / 180.0L;
  long double worst = 0.0L;
  const int64_t limit = int64_t{90} * Fixed::kOne;
  auto check = [&](int64_t raw) {
    Fixed s, c;
    kingpin::fixed::sin_cos_deg(Fixed::from_raw(raw), s, c);
    const long double a = static_cast<long double>(raw) * lsb * rad;
    worst = fmaxl(worst, fabsl(static_cast<long double>(s.raw()) * lsb - sinl(a)) / lsb);
    worst = fmaxl(worst, fabsl(static_cast<long double>(c.raw()) * lsb - cosl(a)) / lsb);
  };
  for (int64_t raw = -limit; raw <= limit; raw += 104729) check(raw);  // ~28,800 angles
  for (int64_t raw : {-limit, limit, int64_t{0}, int64_t{1}, int64_t{-1}, limit - 1, -limit + 1})
    check(raw);
  CHECK_TEXT(worst <= 2.0L,
             ("worst " + std::to_string(static_cast<double>(worst)) + " LSB").c_str());
  Fixed s, c, s90, c90;
  kingpin::fixed::sin_cos_deg(Fixed::from_int(120), s, c);
  kingpin::fixed::sin_cos_deg(Fixed::from_int(90), s90, c90);
  CHECK(s == s90 && c == c90);
  kingpin::fixed::sin_cos_deg(Fixed::from_int(-135), s, c);
  kingpin::fixed::sin_cos_deg(Fixed::from_int(-90), s90, c90);
  CHECK(s == s90 && c == c90);
}
