// The simulated sensors' frames, read with the independent reference codec
// of tests/support: the send order of a cycle, alive counters +1 mod 16 per
// ID, CRCs, values, the fault plan (counts, one fault per even share,
// never two on a frame, reproducible seeds), drops advancing counters,
// corruptions breaking only the CRC, and stalls.
#include <stdint.h>

#include <map>
#include <set>
#include <vector>

#include "can/messages.hpp"
#include "common/input_error.hpp"
#include "sensors/sensor_stream.hpp"
#include "support/fake_bus.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::CycleSource;
using kingpin::host::Fault;
using kingpin::host::FaultOptions;
using kingpin::host::plan_faults;
using kingpin::host::PlannedFault;
using kingpin::host::run_sensor_stream;
using kingpin::host::sensor_raw;
using kingpin::host::SensorCycle;
using kingpin::host::StreamCounts;
using kingpin::host::StreamFrame;

namespace {

// Cycle k at k x 10 ms; slot s carries raw 100 k + s (rack first).
SensorCycle ramp(uint64_t k) {
  SensorCycle c = {};
  c.time_us = k * 10000u;
  for (int s = 0; s < kingpin::host::kSensorSlots; ++s)
    c.raw[s] = static_cast<int32_t>(100 * k) + s;
  return c;
}

std::vector<StreamFrame> collect(uint64_t cycles, const FaultOptions& o,
                                 StreamCounts* counts = nullptr) {
  std::vector<StreamFrame> out;
  const StreamCounts n = run_sensor_stream(cycles, CycleSource(ramp), o, [&](const StreamFrame& f) {
    out.push_back(f);
    return true;
  });
  if (counts != nullptr) *counts = n;
  return out;
}

}  // namespace

TEST_GROUP(SensorStream){};

TEST(SensorStream, CyclesSendTheRackFirstWithCountersAndCrcs) {
  StreamCounts n;
  const std::vector<StreamFrame> frames = collect(40, FaultOptions{}, &n);
  LONGS_EQUAL(200, frames.size());
  LONGS_EQUAL(200, n.written);
  LONGS_EQUAL(40, n.cycles);
  const uint32_t order[5] = {0x130, 0x120, 0x121, 0x122, 0x123};
  for (size_t i = 0; i < frames.size(); ++i) {
    const uint64_t k = i / 5;
    const kingpin::can::CanFrame& f = frames[i].frame;
    LONGS_EQUAL(order[i % 5], f.id);
    LONGS_EQUAL(8, f.dlc);
    UNSIGNED_LONGLONGS_EQUAL(k * 10000, frames[i].time_us);
    CHECK(fake_bus::ref_e2e_ok(f));
    LONGS_EQUAL(k % 16, fake_bus::ref_counter(f));  // wraps 15 -> 0
    LONGS_EQUAL(100 * k + i % 5, fake_bus::ref_get_signed(f.data, 0, 16));
    LONGS_EQUAL(0, fake_bus::ref_get(f.data, 16, 8));  // SensorStatus OK
  }
}

TEST(SensorStream, NotAvailableValuesCarryStatus255) {
  const CycleSource na = [](uint64_t k) {
    SensorCycle c = ramp(k);
    c.raw[2] = kingpin::can::kNotAvailable;
    return c;
  };
  std::vector<StreamFrame> out;
  run_sensor_stream(1, na, FaultOptions{}, [&](const StreamFrame& f) {
    out.push_back(f);
    return true;
  });
  LONGS_EQUAL(0x121, out[2].frame.id);
  LONGS_EQUAL(-32768, fake_bus::ref_get_signed(out[2].frame.data, 0, 16));
  LONGS_EQUAL(255, fake_bus::ref_get(out[2].frame.data, 16, 8));
  CHECK(fake_bus::ref_e2e_ok(out[2].frame));
}

TEST(SensorStream, FaultPlanSpreadsExactCountsOnePerShare) {
  for (const bool seeded : {false, true}) {
    const uint64_t frames = 1000, corrupt = 7, drop = 5;
    const std::vector<PlannedFault> plan =
        plan_faults(frames, corrupt, drop, seeded ? std::optional<uint64_t>(3) : std::nullopt);
    LONGS_EQUAL(12, plan.size());
    uint64_t c = 0, d = 0;
    std::set<uint64_t> at;
    for (size_t j = 0; j < plan.size(); ++j) {
      (plan[j].fault == Fault::corrupt ? c : d)++;
      at.insert(plan[j].frame);
      // Share j of 12 is frames [j * 1000 / 12, (j + 1) * 1000 / 12).
      CHECK(plan[j].frame >= j * frames / 12);
      CHECK(plan[j].frame < (j + 1) * frames / 12);
    }
    LONGS_EQUAL(corrupt, c);
    LONGS_EQUAL(drop, d);
    LONGS_EQUAL(12, at.size());  // never two faults on one frame
  }
  // Every frame faulty is allowed; more is not.
  LONGS_EQUAL(10, plan_faults(10, 4, 6, std::nullopt).size());
  CHECK_THROWS(kingpin::host::InputError, plan_faults(10, 5, 6, std::nullopt));
}

TEST(SensorStream, SeedsAreReproducibleAndMoveTheFaults) {
  const auto a = plan_faults(100000, 50, 50, 11);
  const auto b = plan_faults(100000, 50, 50, 11);
  const auto c = plan_faults(100000, 50, 50, 12);
  const auto unseeded = plan_faults(100000, 50, 50, std::nullopt);
  bool differs = false, differs_unseeded = false;
  for (size_t j = 0; j < a.size(); ++j) {
    UNSIGNED_LONGLONGS_EQUAL(a[j].frame, b[j].frame);
    differs = differs || a[j].frame != c[j].frame;
    differs_unseeded = differs_unseeded || a[j].frame != unseeded[j].frame;
  }
  CHECK(differs);
  CHECK(differs_unseeded);
}

TEST(SensorStream, UnseededFaultsHitDifferentSensors) {
  // 50 cycles, 10 faults: shares of exactly 5 cycles would all land on one
  // sensor if each sat at its share's middle.
  FaultOptions o;
  o.corrupt = 10;
  std::set<uint32_t> ids;
  for (const StreamFrame& f : collect(50, o))
    if (f.corrupted) ids.insert(f.frame.id);
  CHECK(ids.size() >= 4);
}

TEST(SensorStream, DropsAdvanceCountersAndCorruptionsBreakOnlyTheCrc) {
  FaultOptions o;
  o.corrupt = 3;
  o.drop = 4;
  StreamCounts n;
  const std::vector<StreamFrame> frames = collect(100, o, &n);
  LONGS_EQUAL(500 - 4, frames.size());
  LONGS_EQUAL(3, n.corrupted);
  LONGS_EQUAL(4, n.dropped);
  // Per ID: counter jumps add up to the drops; corrupted frames fail the
  // CRC only, their counter and value intact.
  std::map<uint32_t, int> last;
  int missed = 0, bad_crc = 0;
  for (const StreamFrame& f : frames) {
    const int counter = fake_bus::ref_counter(f.frame);
    const int slot = f.slot;
    const uint64_t k = f.time_us / 10000;
    LONGS_EQUAL(k % 16, counter);  // the cycle's counter whatever was dropped
    LONGS_EQUAL(100 * k + static_cast<uint64_t>(slot),
                fake_bus::ref_get_signed(f.frame.data, 0, 16));
    const bool ok = fake_bus::ref_e2e_ok(f.frame);
    CHECK_EQUAL(!f.corrupted, ok);
    if (!ok) ++bad_crc;
    if (last.count(f.frame.id) != 0) missed += ((counter - last[f.frame.id]) & 15) - 1;
    last[f.frame.id] = counter;
  }
  LONGS_EQUAL(3, bad_crc);
  LONGS_EQUAL(4, missed);
}

TEST(SensorStream, AStalledSensorStopsAtItsTime) {
  FaultOptions o;
  o.stall_slot = 3;  // RL
  o.stall_us = 250000;
  o.drop = 10;
  StreamCounts n;
  const std::vector<StreamFrame> frames = collect(50, o, &n);
  LONGS_EQUAL(25, n.stalled);  // cycles at 250 .. 490 ms
  uint64_t last_rl = 0;
  for (const StreamFrame& f : frames)
    if (f.frame.id == 0x122) last_rl = f.time_us;
  CHECK(last_rl < 250000);
  CHECK(last_rl >= 200000);  // drops may take a last frame or two
  LONGS_EQUAL(250 - 25 - 10, frames.size());
}

TEST(SensorStream, PhysicalValuesRoundToTheNearestHundredthWithinTheSignal) {
  LONGS_EQUAL(1234, *sensor_raw(12.34));
  LONGS_EQUAL(-13, *sensor_raw(-0.126));
  LONGS_EQUAL(32767, *sensor_raw(327.67));
  LONGS_EQUAL(-32767, *sensor_raw(-327.67));
  CHECK_FALSE(sensor_raw(327.676).has_value());
  CHECK_FALSE(sensor_raw(-327.68).has_value());  // raw -32768 means "not available"
  CHECK_FALSE(sensor_raw(1e300).has_value());
  CHECK_FALSE(sensor_raw(std::nan("")).has_value());
}
