// Shared pieces of the fixed-point tests: exact 128-bit reference integers
// (the host compiler's own __int128, which the core cannot use and so shares
// no code with wide_int.hpp), a seeded generator, sample counts that shrink
// under the sanitizers, and conversions between the fixed and double worlds.
#pragma once

#include <stdint.h>

#include <string>

#include "fixed/fixed.hpp"
#include "fixed/wide_int.hpp"
#include "kinematics/linkage.hpp"

namespace fixed_helpers {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 Uint128;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// `release` samples in an optimised build; a tenth (at least `floor`) in a
// sanitizer build, where every operation is checked and far slower.
int samples(int release, int floor = 16);

// splitmix64: small, seeded, the same sequence on every run.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next();
  // A uniformly random bit length 0..64, then uniform below that top bit:
  // every magnitude scale is hit about equally often.
  uint64_t log_uniform();
  // Magnitude log-uniform in [0, INT64_MAX], random sign.
  int64_t signed_log_uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);

 private:
  uint64_t state_;
};

inline Uint128 to_u128(kingpin::fixed::U128 v) { return (static_cast<Uint128>(v.hi) << 64) | v.lo; }
inline kingpin::fixed::U128 from_u128(Uint128 v) {
  return {static_cast<uint64_t>(v >> 64), static_cast<uint64_t>(v)};
}

// Text of a 128-bit value (hex), for failure messages.
std::string hex(Uint128 v);

// The value of a raw in units (long double holds every int64 exactly).
inline long double value_of(int64_t raw) {
  return static_cast<long double>(raw) / static_cast<long double>(kingpin::fixed::Fixed::kOne);
}

// A solved fixed-point pose in double, exactly.
kingpin::Pose<double> to_double(const kingpin::Pose<kingpin::fixed::Fixed>& p);

// KINGPIN_SOURCE_DIR "/examples/<name>".
std::string example_path(const char* name);

// The largest error seen so far and where it was seen.
struct Worst {
  double error = 0.0;
  double travel = 0.0;
  double rack = 0.0;
  void note(double e, double at_travel, double at_rack) {
    if (e > error) {
      error = e;
      travel = at_travel;
      rack = at_rack;
    }
  }
};

}  // namespace fixed_helpers
