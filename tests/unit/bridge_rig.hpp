// The bridge on the HAL's in-memory bus, for the bridge_*_test groups: the
// FS tables on all four corners, a manual monotonic clock for the module, a
// manual real-time clock for latencies, and the bridge's reports recorded.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <string>
#include <vector>

#include "bridge/bridge.hpp"
#include "can/messages.hpp"
#include "hal/memory_bus.hpp"
#include "support/fake_bus.hpp"

namespace bridge_rig {

using kingpin::can::Corner;
using kingpin::hal::RxFrame;

inline constexpr int kWaitMs = 10;           // what cmd_bridge passes to step()
inline constexpr size_t kQueueBound = 4096;  // Bridge::kMaxQueue

struct BridgeRig {
  kingpin::hal::MemoryBus bus;
  fake_bus::ManualClock clock;
  uint64_t realtime = 1700000000000000ull;
  std::vector<std::string> reports;
  kingpin::host::Bridge bridge;
  uint8_t counters[0x800] = {};

  // Monotonic time that passes each time the bridge reads the real-time
  // clock (before each read of the bus, for frames without a kernel
  // timestamp, and as it sends): a bridge held up by the scheduler.
  uint64_t preempt_us = 0;

  BridgeRig()
      : bridge(
            bus, clock,
            [this] {
              clock.advance_us(preempt_us);
              return realtime;
            },
            [this](const std::string& s) { reports.push_back(s); }) {
    const fake_bus::FsSetup& s = fake_bus::fs_setup();
    kingpin::module::Module& m = bridge.module();
    m.set_corner(Corner::fl, &s.front);
    m.set_corner(Corner::fr, &s.front);
    m.set_corner(Corner::rl, &s.rear);
    m.set_corner(Corner::rr, &s.rear);
    m.set_geometry_id(s.geometry_id);
  }

  // A sensor frame with the ID's next alive counter.
  RxFrame sensor(uint32_t id, int32_t raw, uint64_t ts = 0, uint8_t status = 0) {
    uint8_t& c = counters[id & 0x7FFu];
    RxFrame rx = {};
    rx.frame = fake_bus::ref_sensor_frame(id, raw, status, c);
    rx.kernel_ts_us = ts;
    c = static_cast<uint8_t>((c + 1) & 0x0Fu);
    return rx;
  }
  void push_travel(Corner c, double mm, uint64_t ts = 0) {
    bus.push(sensor(fake_bus::id_of(fake_bus::kRideHeight, c), fake_bus::raw_mm(mm), ts));
  }
  void push_rack(double mm) { bus.push(sensor(fake_bus::kRack, fake_bus::raw_mm(mm))); }
  void step() { bridge.step(kWaitMs); }
  void advance_ms(uint64_t ms) {
    clock.advance_ms(ms);
    realtime += ms * 1000u;
  }
  const kingpin::module::Counters& module() { return bridge.module().counters(); }
  size_t sent() const { return bus.sent().size(); }
  size_t failed_attempts() const { return static_cast<size_t>(bus.send_attempts()) - sent(); }
  std::vector<fake_bus::AlignmentMsg> alignments(Corner c, size_t from = 0) const {
    std::vector<fake_bus::AlignmentMsg> out;
    for (size_t i = from; i < bus.sent().size(); ++i)
      if (bus.sent()[i].id == fake_bus::id_of(fake_bus::kAlignment, c))
        out.push_back(fake_bus::decode_alignment(bus.sent()[i]));
    return out;
  }
};

inline bool contains(const std::string& s, const char* what) {
  return s.find(what) != std::string::npos;
}

}  // namespace bridge_rig
