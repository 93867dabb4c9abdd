// 128-bit unsigned arithmetic from 32-bit limbs, for the fixed-point type's
// wide products, quotients and square roots. Cortex-M has no __int128, and
// one portable routine on every target keeps results bit-identical.
// Every loop has a compile-time bound.
#pragma once

#include <stdint.h>

namespace kingpin::fixed {

struct U128 {
  uint64_t hi;
  uint64_t lo;
};

// |v| as an unsigned value: exact for every int64_t, INT64_MIN included.
constexpr uint64_t magnitude(int64_t v) {
  return v < 0 ? uint64_t{0} - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
}

// Full 64 x 64 -> 128-bit product (four 32 x 32 -> 64 partial products).
constexpr U128 mul_wide(uint64_t a, uint64_t b) {
  const uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32;
  const uint64_t b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0;
  const uint64_t p01 = a0 * b1;
  const uint64_t p10 = a1 * b0;
  const uint64_t p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xFFFFFFFFu)};
}

constexpr U128 add(U128 a, uint64_t b) {
  const uint64_t lo = a.lo + b;
  return {a.hi + (lo < b ? 1u : 0u), lo};
}

// a >> s for 0 < s < 64.
constexpr U128 shift_right(U128 a, int s) { return {a.hi >> s, (a.lo >> s) | (a.hi << (64 - s))}; }

// a << s for 0 < s < 64.
constexpr U128 shift_left(uint64_t a, int s) { return {a >> (64 - s), a << s}; }

// floor(n / d) for d != 0 by restoring long division, one bit per step
// (128 steps). `overflow` is set when the quotient needs more than 64 bits.
constexpr uint64_t div_wide(U128 n, uint64_t d, uint64_t& remainder, bool& overflow) {
  overflow = n.hi >= d;  // quotient >= 2^64
  uint64_t q = 0;
  uint64_t r = 0;
  for (int bit = 127; bit >= 0; --bit) {
    const uint64_t next = bit >= 64 ? (n.hi >> (bit - 64)) & 1u : (n.lo >> bit) & 1u;
    const bool carry = (r >> 63) != 0;  // r * 2 would exceed 64 bits
    r = (r << 1) | next;
    if (carry || r >= d) {
      r -= d;
      if (bit < 64) q |= uint64_t{1} << bit;
    }
  }
  remainder = r;
  return q;
}

// The number of significant bits of v: 0 for 0, 64 for v >= 2^63.
// A binary search in a fixed six steps (no data-dependent loop, no
// compiler builtin).
constexpr int bit_length(uint64_t v) {
  int n = 0;
  for (int half = 32; half >= 1; half /= 2) {
    if ((v >> half) != 0) {
      v >>= half;
      n += half;
    }
  }
  return n + (v != 0 ? 1 : 0);
}

constexpr int bit_length(U128 v) { return v.hi != 0 ? 64 + bit_length(v.hi) : bit_length(v.lo); }

// Two bits of n, those at 2 pair + 1 and 2 pair.
constexpr uint64_t bit_pair(U128 n, int pair) {
  return pair >= 32 ? (n.hi >> (2 * (pair - 32))) & 3u : (n.lo >> (2 * pair)) & 3u;
}

// floor(sqrt(n)), bit by bit, from n's highest non-zero pair of bits (the
// pairs above it leave root and remainder zero). While the root stays
// below 2^62 (n < 2^124: every use in the core) the remainder and the trial
// subtrahend fit 64 bits; above that they take 128.
constexpr uint64_t isqrt_wide(U128 n) {
  const int top = (bit_length(n) - 1) / 2;  // -1 for n = 0: no pairs
  uint64_t root = 0;
  if (n.hi < (uint64_t{1} << 60)) {
    uint64_t rem = 0;  // n - root^2 of the bits consumed so far, < 2 root + 1
    for (int pair = top; pair >= 0; --pair) {
      rem = (rem << 2) | bit_pair(n, pair);
      const uint64_t trial = (root << 2) | 1u;
      root <<= 1;
      if (rem >= trial) {
        rem -= trial;
        root |= 1u;
      }
    }
    return root;
  }
  U128 rem = {0, 0};
  for (int pair = top; pair >= 0; --pair) {
    // Bring down the next two bits of n.
    const uint64_t two = bit_pair(n, pair);
    rem = {(rem.hi << 2) | (rem.lo >> 62), (rem.lo << 2) | two};
    // Trial subtrahend 4 root + 1 (fits 66 bits: root < 2^64).
    const U128 trial = {root >> 62, (root << 2) | 1u};
    root <<= 1;
    const bool fits = rem.hi > trial.hi || (rem.hi == trial.hi && rem.lo >= trial.lo);
    if (fits) {
      const uint64_t lo = rem.lo - trial.lo;
      rem = {rem.hi - trial.hi - (rem.lo < trial.lo ? 1u : 0u), lo};
      root |= 1u;
    }
  }
  return root;
}

}  // namespace kingpin::fixed
