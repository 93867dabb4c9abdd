// The 32-bit-limb 128-bit arithmetic of firmware/fixed/wide_int.hpp against
// the host compiler's native unsigned __int128, over edge values (the limb
// and word boundaries) and seeded random inputs of every magnitude.
#include <stdint.h>

#include <string>
#include <vector>

#include "fixed/wide_int.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::from_u128;
using fixed_helpers::hex;
using fixed_helpers::Rng;
using fixed_helpers::to_u128;
using fixed_helpers::Uint128;
using kingpin::fixed::U128;

namespace {

constexpr uint64_t kMax64 = UINT64_MAX;

// 64-bit values at and around every limb and word boundary.
std::vector<uint64_t> edge64() {
  std::vector<uint64_t> v = {0,
                             1,
                             2,
                             3,
                             0xFFFFFFFFull,
                             0x100000000ull,
                             0x100000001ull,
                             0xFFFFFFFEull,
                             0x1FFFFFFFFull,
                             0xFFFFFFFF00000000ull,
                             0xFFFFFFFF00000001ull,
                             0x00000000FFFFFFFFull,
                             0x8000000000000000ull,
                             0x7FFFFFFFFFFFFFFFull,
                             0x8000000000000001ull,
                             0xAAAAAAAAAAAAAAAAull,
                             0x5555555555555555ull,
                             kMax64 - 1,
                             kMax64};
  for (int s = 0; s < 64; s += 7) {
    v.push_back(uint64_t{1} << s);
    v.push_back((uint64_t{1} << s) - 1);
  }
  return v;
}

// 128-bit values: every pair of 64-bit edges as (hi, lo).
std::vector<Uint128> edge128() {
  std::vector<Uint128> v;
  for (uint64_t hi : edge64())
    for (uint64_t lo : edge64()) v.push_back((static_cast<Uint128>(hi) << 64) | lo);
  return v;
}

Uint128 random128(Rng& rng) {
  // Bit length uniform over 0..128, so small and huge values both occur.
  const uint64_t hi = rng.log_uniform();
  const uint64_t lo = rng.next();
  const int mode = static_cast<int>(rng.next() % 3u);
  if (mode == 0) return rng.log_uniform();                      // < 2^64
  if (mode == 1) return (static_cast<Uint128>(hi) << 64) | lo;  // >= 2^64 mostly
  return (static_cast<Uint128>(rng.next()) << 64) | lo;         // full width
}

void check_mul(uint64_t a, uint64_t b) {
  const Uint128 expected = static_cast<Uint128>(a) * b;
  const Uint128 got = to_u128(kingpin::fixed::mul_wide(a, b));
  if (got != expected) {
    FAIL(("mul_wide(" + hex(a) + ", " + hex(b) + ") = " + hex(got) + ", expected " + hex(expected))
             .c_str());
  }
}

void check_div(Uint128 n, uint64_t d) {
  uint64_t rem = 0;
  bool overflow = false;
  const uint64_t q = kingpin::fixed::div_wide(from_u128(n), d, rem, overflow);
  const Uint128 eq = n / d;
  const bool expect_overflow = (eq >> 64) != 0;
  const std::string what = "div_wide(" + hex(n) + ", " + hex(d) + ")";
  CHECK_TEXT(overflow == expect_overflow, (what + ": overflow flag").c_str());
  if (!expect_overflow) {
    CHECK_TEXT(q == static_cast<uint64_t>(eq), (what + ": quotient " + hex(q)).c_str());
    CHECK_TEXT(rem == static_cast<uint64_t>(n % d), (what + ": remainder " + hex(rem)).c_str());
  }
}

// r = floor(sqrt(n)) exactly when r^2 <= n < (r + 1)^2.
void check_isqrt(Uint128 n) {
  const uint64_t r = kingpin::fixed::isqrt_wide(from_u128(n));
  const Uint128 r2 = static_cast<Uint128>(r) * r;
  const std::string what = "isqrt_wide(" + hex(n) + ") = " + hex(r);
  CHECK_TEXT(r2 <= n, what.c_str());
  if (r != kMax64) {  // (2^64)^2 exceeds every 128-bit n
    const Uint128 next = static_cast<Uint128>(r + 1) * (r + 1);
    CHECK_TEXT(n < next, what.c_str());
  }
}

}  // namespace

TEST_GROUP(FixedWideInt){};

TEST(FixedWideInt, MulWideEdges) {
  for (uint64_t a : edge64())
    for (uint64_t b : edge64()) check_mul(a, b);
}

TEST(FixedWideInt, MulWideRandom) {
  Rng rng(0x5EED0001);
  const int n = fixed_helpers::samples(200000);
  for (int i = 0; i < n; ++i) {
    check_mul(rng.next(), rng.next());
    check_mul(rng.log_uniform(), rng.log_uniform());
  }
}

TEST(FixedWideInt, MulWideIsConstexpr) {
  constexpr U128 p = kingpin::fixed::mul_wide(kMax64, kMax64);  // 2^128 - 2^65 + 1
  static_assert(p.hi == kMax64 - 1 && p.lo == 1, "2^128 - 2^65 + 1");
  CHECK(p.hi == kMax64 - 1);
}

TEST(FixedWideInt, AddAndShifts) {
  Rng rng(0x5EED0002);
  const int n = fixed_helpers::samples(50000);
  for (int i = 0; i < n; ++i) {
    const Uint128 a = random128(rng);
    const uint64_t b = (i & 1) != 0 ? rng.next() : rng.log_uniform();
    CHECK(to_u128(kingpin::fixed::add(from_u128(a), b)) == a + b);  // mod 2^128, as a U128 holds
    const int s = 1 + static_cast<int>(rng.next() % 63u);
    CHECK(to_u128(kingpin::fixed::shift_right(from_u128(a), s)) == a >> s);
    const uint64_t c = rng.log_uniform();
    CHECK(to_u128(kingpin::fixed::shift_left(c, s)) == static_cast<Uint128>(c) << s);
  }
  // The carry out of the low word.
  CHECK(to_u128(kingpin::fixed::add({0, kMax64}, 1)) == static_cast<Uint128>(1) << 64);
  CHECK(to_u128(kingpin::fixed::add({5, kMax64}, kMax64)) ==
        ((static_cast<Uint128>(6) << 64) | (kMax64 - 1)));
}

TEST(FixedWideInt, DivWideEdges) {
  const std::vector<uint64_t> divisors = edge64();
  for (Uint128 n : edge128())
    for (uint64_t d : divisors)
      if (d != 0) check_div(n, d);
}

TEST(FixedWideInt, DivWideOverflowBoundary) {
  // The quotient needs 65 bits exactly when n >= d * 2^64.
  const uint64_t ds[] = {1, 2, 3, 0xFFFFFFFFull, 0x100000000ull, 0x8000000000000000ull, kMax64};
  for (uint64_t d : ds) {
    const Uint128 limit = static_cast<Uint128>(d) << 64;  // smallest n that overflows
    check_div(limit, d);
    check_div(limit - 1, d);  // quotient 2^64 - 1: the largest that fits
    uint64_t rem = 0;
    bool overflow = true;
    const uint64_t q = kingpin::fixed::div_wide(from_u128(limit - 1), d, rem, overflow);
    CHECK_FALSE(overflow);
    CHECK(q == kMax64);
    CHECK(rem == d - 1);
    kingpin::fixed::div_wide(from_u128(limit), d, rem, overflow);
    CHECK(overflow);
  }
}

TEST(FixedWideInt, DivWideRandom) {
  Rng rng(0x5EED0003);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) {
    uint64_t d = (i % 3 == 0) ? rng.next() : rng.log_uniform();
    if (d == 0) d = 1;
    // Mostly numerators whose quotient fits (the fixed-point division's
    // case), some that overflow.
    Uint128 num = random128(rng);
    if (i % 4 != 0) num = static_cast<Uint128>(d) * rng.next() + (rng.next() % d);
    check_div(num, d);
  }
}

TEST(FixedWideInt, IsqrtWideEdges) {
  for (Uint128 n : edge128()) check_isqrt(n);
  const Uint128 all_ones = ~static_cast<Uint128>(0);
  CHECK(kingpin::fixed::isqrt_wide(from_u128(all_ones)) == kMax64);
  CHECK(kingpin::fixed::isqrt_wide({0, 0}) == 0);
  // Perfect squares and their neighbours, over every magnitude.
  Rng rng(0x5EED0004);
  const int n = fixed_helpers::samples(20000);
  for (int i = 0; i < n; ++i) {
    const uint64_t r = rng.log_uniform();
    const Uint128 sq = static_cast<Uint128>(r) * r;
    CHECK(kingpin::fixed::isqrt_wide(from_u128(sq)) == r);
    if (sq != 0) check_isqrt(sq - 1);
    if (r != kMax64) check_isqrt(sq + 1);
    if (r != kMax64) check_isqrt(sq + 2 * static_cast<Uint128>(r));  // (r+1)^2 - 1
  }
}

// isqrt_wide keeps its remainder in 64 bits below n = 2^124 (a root below
// 2^62) and in 128 above: both sides of that boundary, and roots there.
TEST(FixedWideInt, IsqrtWideAtItsPathBoundary) {
  const Uint128 b = static_cast<Uint128>(1) << 124;
  for (Uint128 d = 0; d <= 3; ++d) {
    check_isqrt(b - 1 - d);
    check_isqrt(b + d);
  }
  const uint64_t roots[] = {(uint64_t{1} << 62) - 2, (uint64_t{1} << 62) - 1, uint64_t{1} << 62,
                            (uint64_t{1} << 62) + 1};
  for (uint64_t r : roots) {
    const Uint128 sq = static_cast<Uint128>(r) * r;
    CHECK(kingpin::fixed::isqrt_wide(from_u128(sq)) == r);
    check_isqrt(sq - 1);
    check_isqrt(sq + 2 * static_cast<Uint128>(r));
  }
  Rng rng(0x5EED0006);
  const int n = fixed_helpers::samples(20000);
  for (int i = 0; i < n; ++i) {
    const uint64_t hi = (uint64_t{1} << 59) + (rng.next() >> 3);  // [2^59, 2^61 + 2^59)
    check_isqrt((static_cast<Uint128>(hi) << 64) | rng.next());
  }
}

// bit_length against counting the shifts to zero, for every power of two,
// its neighbours and random values, in 64 and 128 bits.
TEST(FixedWideInt, BitLength) {
  auto reference = [](Uint128 v) {
    int n = 0;
    while (v != 0) {
      v >>= 1;
      ++n;
    }
    return n;
  };
  auto check = [&](Uint128 v) {
    LONGS_EQUAL(reference(v), kingpin::fixed::bit_length(from_u128(v)));
    if ((v >> 64) == 0)
      LONGS_EQUAL(reference(v), kingpin::fixed::bit_length(static_cast<uint64_t>(v)));
  };
  check(0);
  for (int b = 0; b < 128; ++b) {
    const Uint128 p = static_cast<Uint128>(1) << b;
    check(p);
    check(p - 1);
    check(p + 1);
  }
  check(~static_cast<Uint128>(0));
  Rng rng(0x5EED0007);
  for (int i = 0; i < 10000; ++i) check(random128(rng) >> (rng.next() % 128));
}

TEST(FixedWideInt, IsqrtWideRandom) {
  Rng rng(0x5EED0005);
  const int n = fixed_helpers::samples(100000);
  for (int i = 0; i < n; ++i) check_isqrt(random128(rng));
}
