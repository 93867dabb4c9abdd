// Fixed (Q39.24) +, -, *, / against the exact rational results, formed
// with the host's native __int128: a result must be the exact value rounded
// to nearest with ties away from zero, and saturate to +-max (never wrap)
// when the rounded value does not fit.
#include <stdint.h>

#include <string>

#include "fixed/fixed.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::Int128;
using fixed_helpers::Rng;
using kingpin::fixed::Fixed;

namespace {

constexpr int64_t kMax = Fixed::kMaxRaw;
constexpr int64_t kMin = Fixed::kMinRaw;
constexpr Int128 kOne = Fixed::kOne;

Fixed raw(int64_t r) { return Fixed::from_raw(r); }

std::string text(const char* op, int64_t a, int64_t b, int64_t got) {
  return std::string(op) + "(" + std::to_string(a) + ", " + std::to_string(b) +
         ") = " + std::to_string(got);
}

Int128 abs128(Int128 v) { return v < 0 ? -v : v; }

// Checks that `got` is num/den (den > 0) rounded to nearest, ties away from
// zero, or the saturation of a rounded value beyond the range. Stated as a
// property of `got`, not by recomputing the rounding: with err = got*den -
// num, |err| < den/2, or |err| = den/2 and got lies farther from zero than
// num/den does.
void check_rounded(Int128 num, Int128 den, int64_t got, const std::string& what) {
  // The correctly rounded value, saturated: the nearest of the two integers
  // around num/den that is in range.
  const Int128 err = static_cast<Int128>(got) * den - num;
  const bool exact_fits = num <= static_cast<Int128>(kMax) * den + den / 2 &&
                          num >= static_cast<Int128>(kMin) * den - den / 2;
  if (got == kMax && num > static_cast<Int128>(kMax) * den) {
    // Saturated high: the exact value exceeds max (then rounding can only
    // reach max or beyond).
    CHECK_TEXT(err < 0, what.c_str());
    return;
  }
  if (got == kMin && num < static_cast<Int128>(kMin) * den) {
    CHECK_TEXT(err > 0, what.c_str());
    return;
  }
  CHECK_TEXT(exact_fits, (what + ": exact value out of range but not saturated").c_str());
  const Int128 twice = 2 * abs128(err);
  if (twice < den) return;
  CHECK_TEXT(twice == den, (what + ": not rounded to nearest").c_str());
  // A tie: away from zero means got has num's sign and err too.
  CHECK_TEXT((num > 0 && err > 0) || (num < 0 && err < 0),
             (what + ": tie not away from zero").c_str());
}

void check_add(int64_t a, int64_t b) {
  const int64_t got = (raw(a) + raw(b)).raw();
  Int128 exact = static_cast<Int128>(a) + b;
  if (exact > kMax) exact = kMax;
  if (exact < kMin) exact = kMin;
  CHECK_TEXT(static_cast<Int128>(got) == exact, text("add", a, b, got).c_str());
  const int64_t diff = (raw(a) - raw(b)).raw();
  Int128 exact_diff = static_cast<Int128>(a) - b;
  if (exact_diff > kMax) exact_diff = kMax;
  if (exact_diff < kMin) exact_diff = kMin;
  CHECK_TEXT(static_cast<Int128>(diff) == exact_diff, text("sub", a, b, diff).c_str());
}

void check_mul(int64_t a, int64_t b) {
  const int64_t got = (raw(a) * raw(b)).raw();
  // (a / 2^24) (b / 2^24) in units of 2^-24: a b / 2^24.
  check_rounded(static_cast<Int128>(a) * b, kOne, got, text("mul", a, b, got));
}

void check_div(int64_t a, int64_t b) {
  const int64_t got = (raw(a) / raw(b)).raw();
  // (a / 2^24) / (b / 2^24) in units of 2^-24: a 2^24 / b.
  Int128 num = static_cast<Int128>(a) * kOne;
  Int128 den = b;
  if (den < 0) {
    num = -num;
    den = -den;
  }
  check_rounded(num, den, got, text("div", a, b, got));
}

// Raw values at the interesting places: zero, one LSB, one, the rounding
// half-way points of a product, and the ends of the range.
const int64_t kEdges[] = {0,
                          1,
                          -1,
                          2,
                          (int64_t{1} << 23) - 1,
                          int64_t{1} << 23,
                          (int64_t{1} << 23) + 1,
                          Fixed::kOne - 1,
                          Fixed::kOne,
                          Fixed::kOne + 1,
                          -Fixed::kOne,
                          3 * Fixed::kOne / 2,
                          int64_t{1} << 31,
                          (int64_t{1} << 31) + 1,
                          int64_t{1} << 32,
                          int64_t{1} << 39,
                          int64_t{1} << 40,
                          (int64_t{1} << 43) + 12345,
                          int64_t{1} << 47,
                          int64_t{1} << 62,
                          kMax - 1,
                          kMax,
                          kMin + 1,
                          kMin};

}  // namespace

TEST_GROUP(FixedArith){};

TEST(FixedArith, FromIntIsExact) {
  const int values[] = {0, 1, -1, 2, 1000, -1000, 32767, -32768, 1 << 20, INT32_MAX, INT32_MIN};
  for (int n : values)
    LONGLONGS_EQUAL(static_cast<int64_t>(n) * (int64_t{1} << 24), Fixed::from_int(n).raw());
}

TEST(FixedArith, FromRatioIsRoundedToNearest) {
  Rng rng(0xA11CE001);
  const int n = fixed_helpers::samples(20000);
  for (int i = 0; i < n; ++i) {
    int num = static_cast<int>(static_cast<int64_t>(rng.next() % 2000001u) - 1000000);
    int den = static_cast<int>(static_cast<int64_t>(rng.next() % 2001u) - 1000);
    if (den == 0) den = 7;
    if (i % 5 == 0) num = static_cast<int>(static_cast<int32_t>(rng.next()));  // full int range
    const int64_t got = Fixed::from_ratio(num, den).raw();
    Int128 p = static_cast<Int128>(num) * kOne;
    Int128 q = den;
    if (q < 0) {
      p = -p;
      q = -q;
    }
    check_rounded(p, q, got, text("from_ratio", num, den, got));
  }
  LONGLONGS_EQUAL(Fixed::kOne / 2, Fixed::from_ratio(1, 2).raw());
  LONGLONGS_EQUAL(5592405, Fixed::from_ratio(1, 3).raw());     // 2^24/3 = 5592405.33
  LONGLONGS_EQUAL(11184811, Fixed::from_ratio(2, 3).raw());    // 11184810.67
  LONGLONGS_EQUAL(-11184811, Fixed::from_ratio(-2, 3).raw());  // symmetric
  LONGLONGS_EQUAL(-11184811, Fixed::from_ratio(2, -3).raw());
  LONGLONGS_EQUAL(16777, Fixed::from_ratio(1, 1000).raw());  // 16777.216
}

TEST(FixedArith, AddSubExactOrSaturated) {
  for (int64_t a : kEdges)
    for (int64_t b : kEdges) {
      check_add(a, b);
      check_add(-a, b);
    }
  Rng rng(0xA11CE002);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) check_add(rng.signed_log_uniform(), rng.signed_log_uniform());
}

TEST(FixedArith, SaturatesInsteadOfWrapping) {
  LONGLONGS_EQUAL(kMax, (raw(kMax) + raw(1)).raw());
  LONGLONGS_EQUAL(kMax, (raw(kMax) + raw(kMax)).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMin) - raw(1)).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMin) + raw(kMin)).raw());
  LONGLONGS_EQUAL(kMax, (raw(kMax) - raw(kMin)).raw());
  LONGLONGS_EQUAL(0, (raw(kMax) + raw(kMin)).raw());
  LONGLONGS_EQUAL(kMax, (raw(kMax) * Fixed::from_int(2)).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMax) * Fixed::from_int(-2)).raw());
  LONGLONGS_EQUAL(kMax, (raw(kMin) * raw(kMin)).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMin) * raw(kMax)).raw());
  LONGLONGS_EQUAL(kMax,
                  (Fixed::from_int(1 << 20) * Fixed::from_int(1 << 20)).raw());  // 2^40 > 2^39
  LONGLONGS_EQUAL(kMax, (raw(kMax) / raw(1)).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMax) / raw(-1)).raw());
  LONGLONGS_EQUAL(kMin, (Fixed::from_int(-(1 << 16)) / raw(1)).raw());         // -2^40
  LONGLONGS_EQUAL(-(int64_t{1} << 49), (Fixed::from_int(-2) / raw(1)).raw());  // -2^25 fits
  // The range is symmetric, so negation is exact at both ends, and a raw
  // below the range is clamped to it.
  LONGLONGS_EQUAL(kMin, (-raw(kMax)).raw());
  LONGLONGS_EQUAL(kMax, (-raw(kMin)).raw());
  LONGLONGS_EQUAL(kMin, Fixed::from_raw(INT64_MIN).raw());
  // Just inside the range: exact, no saturation.
  LONGLONGS_EQUAL(kMax, (raw(kMax - 1) + raw(1)).raw());
  LONGLONGS_EQUAL(kMin + 1, (raw(kMin) + raw(1)).raw());
}

TEST(FixedArith, DivisionByZeroSaturatesByDividendSign) {
  LONGLONGS_EQUAL(kMax, (Fixed::from_int(1) / Fixed()).raw());
  LONGLONGS_EQUAL(kMax, (raw(1) / Fixed()).raw());
  LONGLONGS_EQUAL(kMax, (raw(kMax) / Fixed()).raw());
  LONGLONGS_EQUAL(kMin, (Fixed::from_int(-1) / Fixed()).raw());
  LONGLONGS_EQUAL(kMin, (raw(-1) / Fixed()).raw());
  LONGLONGS_EQUAL(kMin, (raw(kMin) / Fixed()).raw());
}

TEST(FixedArith, MulRoundedToNearestTiesAway) {
  for (int64_t a : kEdges)
    for (int64_t b : kEdges) {
      check_mul(a, b);
      check_mul(-a, b);
    }
  // Exact ties: (2k+1) * 2^23 / 2^24 = k + 1/2.
  LONGLONGS_EQUAL(1, (raw(1) * raw(int64_t{1} << 23)).raw());
  LONGLONGS_EQUAL(-1, (raw(-1) * raw(int64_t{1} << 23)).raw());
  LONGLONGS_EQUAL(2, (raw(3) * raw(int64_t{1} << 23)).raw());
  LONGLONGS_EQUAL(-2, (raw(3) * raw(-(int64_t{1} << 23))).raw());
  LONGLONGS_EQUAL(0, (raw(1) * raw((int64_t{1} << 23) - 1)).raw());
  Rng rng(0xA11CE003);
  const int n = fixed_helpers::samples(200000);
  for (int i = 0; i < n; ++i) {
    check_mul(rng.signed_log_uniform(), rng.signed_log_uniform());
    // Operands of the kinematics' size: |v| < 2^20 units.
    const int64_t a = static_cast<int64_t>(rng.next() >> 20) - (int64_t{1} << 43);
    const int64_t b = static_cast<int64_t>(rng.next() >> 20) - (int64_t{1} << 43);
    check_mul(a, b);
  }
}

// The multiply takes one of three paths by operand size (both magnitudes
// below 2^32, one of them, neither): each path's edges, its rounding ties
// and, for the wide paths, the saturation boundary, against the exact
// product.
TEST(FixedArith, MulEveryPathAtItsEdges) {
  const int64_t k32 = int64_t{1} << 32;
  const int64_t sizes[] = {
      0,       1,   3,       (int64_t{1} << 23) + 1, Fixed::kOne,      k32 - 2,
      k32 - 1, k32, k32 + 1, 3 * k32 + 12345,        int64_t{1} << 40, (int64_t{1} << 55) + 7,
      kMax};
  for (int64_t a : sizes)
    for (int64_t b : sizes) {
      check_mul(a, b);
      check_mul(-a, b);
      check_mul(a, -b);
      check_mul(-a, -b);
    }
  // Exact ties (the product is 2^23 modulo 2^24) in each path.
  const int64_t tie_pairs[][2] = {
      {3, int64_t{1} << 23},                                               // one product
      {(int64_t{1} << 40) + 1, int64_t{1} << 23},                          // two
      {(int64_t{1} << 33) + 1, (int64_t{1} << 33) + (int64_t{1} << 23)}};  // four
  for (const auto& t : tie_pairs) {
    const Int128 p = static_cast<Int128>(t[0]) * t[1];
    CHECK(p % kOne == kOne / 2);
    LONGLONGS_EQUAL(static_cast<int64_t>(p / kOne) + 1, (raw(t[0]) * raw(t[1])).raw());
    LONGLONGS_EQUAL(-(static_cast<int64_t>(p / kOne) + 1), (raw(-t[0]) * raw(t[1])).raw());
    check_mul(t[0], t[1]);
    check_mul(t[1], -t[0]);
  }
  // Around the largest product that fits (|a b| / 2^24 just below 2^63),
  // with the smaller operand below 2^32 and above it.
  const int64_t small_b[] = {(int64_t{1} << 31) + 1, k32 - 1, k32 + 3, int64_t{1} << 40};
  for (int64_t b : small_b) {
    const Int128 limit = (static_cast<Int128>(kMax) * kOne + kOne / 2) / b;
    for (int64_t d = -3; d <= 3; ++d) {
      const int64_t a = static_cast<int64_t>(limit) + d;
      check_mul(a, b);
      check_mul(-a, b);
    }
  }
  // Random operands around the path boundaries.
  Rng rng(0xA11CE007);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) {
    const int64_t a = static_cast<int64_t>(rng.next() % (uint64_t{1} << 34)) - (int64_t{1} << 33);
    const int64_t b = static_cast<int64_t>(rng.next() % (uint64_t{1} << 34)) - (int64_t{1} << 33);
    check_mul(a, b);
  }
}

TEST(FixedArith, DivRoundedToNearestTiesAway) {
  for (int64_t a : kEdges)
    for (int64_t b : kEdges)
      if (b != 0) {
        check_div(a, b);
        check_div(-a, b);
      }
  // Exact ties: 2^-24 / 2 = half an LSB.
  LONGLONGS_EQUAL(1, (raw(1) / Fixed::from_int(2)).raw());
  LONGLONGS_EQUAL(-1, (raw(-1) / Fixed::from_int(2)).raw());
  LONGLONGS_EQUAL(-1, (raw(1) / Fixed::from_int(-2)).raw());
  LONGLONGS_EQUAL(2, (raw(3) / Fixed::from_int(2)).raw());
  LONGLONGS_EQUAL(0, (raw(1) / Fixed::from_int(3)).raw());
  // The largest quotient that fits, and the first that does not.
  LONGLONGS_EQUAL(kMax, (raw(kMax) / Fixed::from_int(1)).raw());
  LONGLONGS_EQUAL(kMax, (raw(int64_t{1} << 40) / raw(1)).raw());
  Rng rng(0xA11CE004);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) {
    int64_t b = rng.signed_log_uniform();
    if (b == 0) b = 1;
    check_div(rng.signed_log_uniform(), b);
    const int64_t a = static_cast<int64_t>(rng.next() >> 20) - (int64_t{1} << 43);
    int64_t c = static_cast<int64_t>(rng.next() >> 24) - (int64_t{1} << 39);
    if (c == 0) c = -3;
    check_div(a, c);
  }
}

// half(a) is the solver's cheap a / 2: it must be division's result to the
// bit (and so a/2 correctly rounded, ties away from zero) for every input.
TEST(FixedArith, HalfIsDivisionByTwo) {
  const Fixed two = Fixed::from_int(2);
  auto check_half = [&](int64_t a) {
    const int64_t got = half(raw(a)).raw();
    LONGLONGS_EQUAL_TEXT((raw(a) / two).raw(), got, text("half", a, 2, got).c_str());
    check_rounded(a, 2, got, text("half", a, 2, got));
  };
  for (int64_t a : kEdges) {
    check_half(a);
    check_half(-a);
  }
  for (int64_t a = -1000; a <= 1000; ++a) check_half(a);  // every tie near zero
  // Ties away from zero, by hand: 3/2 -> 2, -3/2 -> -2, 1/2 -> 1.
  LONGLONGS_EQUAL(2, half(raw(3)).raw());
  LONGLONGS_EQUAL(-2, half(raw(-3)).raw());
  LONGLONGS_EQUAL(1, half(raw(1)).raw());
  LONGLONGS_EQUAL(int64_t{1} << 62, half(raw(kMax)).raw());
  LONGLONGS_EQUAL(-(int64_t{1} << 62), half(raw(kMin)).raw());
  Rng rng(0xA11CE006);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) check_half(rng.signed_log_uniform());
}

TEST(FixedArith, AgreesWithLongDouble) {
  // A coarse second opinion in a different arithmetic: moderate operands,
  // whose exact product and quotient long double's 64-bit mantissa holds
  // to far below an LSB.
  Rng rng(0xA11CE005);
  const int n = fixed_helpers::samples(20000);
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-2000.0, 2000.0);
    const double y = rng.uniform(-2000.0, 2000.0);
    const Fixed a = raw(static_cast<int64_t>(x * 16777216.0));
    const Fixed b = raw(static_cast<int64_t>(y * 16777216.0));
    const long double va = fixed_helpers::value_of(a.raw());
    const long double vb = fixed_helpers::value_of(b.raw());
    const long double lsb = 1.0L / 16777216.0L;
    const long double e_mul = fixed_helpers::value_of((a * b).raw()) - va * vb;
    CHECK(e_mul <= 0.5L * lsb * (1.0L + 1e-9L) && e_mul >= -0.5L * lsb * (1.0L + 1e-9L));
    if (b.raw() != 0) {
      const long double e_div = fixed_helpers::value_of((a / b).raw()) - va / vb;
      CHECK(e_div <= 0.5L * lsb * (1.0L + 1e-9L) && e_div >= -0.5L * lsb * (1.0L + 1e-9L));
    }
  }
}

TEST(FixedArith, Comparisons) {
  const Fixed a = raw(-5), b = raw(7);
  CHECK(a < b);
  CHECK(b > a);
  CHECK(a <= a);
  CHECK(a >= a);
  CHECK(a != b);
  CHECK(a == raw(-5));
  CHECK_FALSE(b < a);
  CHECK(raw(kMin) < raw(kMax));
  CHECK(Fixed() == raw(0));
}
