#include "hal/clock.hpp"

#include <time.h>

namespace kingpin::hal {
namespace {

uint64_t read(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

uint64_t monotonic_us() { return read(CLOCK_MONOTONIC); }
uint64_t realtime_us() { return read(CLOCK_REALTIME); }

}  // namespace kingpin::hal
