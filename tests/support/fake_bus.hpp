// Test doubles and references for the CAN and module tests:
//  - RecordingSink: a FrameSink that records every frame (or refuses them);
//  - ManualClock: a Clock the test sets;
//  - an independent reference codec written from the issue text (bit-by-bit
//    Intel signals, a table-driven CRC-8/SAE-J1850, E2E over the ID as two
//    little-endian bytes then payload bytes 0..6, byte 7 = CRC), sharing no
//    code with firmware/can, to build input frames and read output frames;
//  - the FS front / rear tables built once (module::configure) and the
//    double engine's linkages of the same files, for expected values;
//  - Rig: sink + clock + module, with per-ID alive counters for inputs.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "can/can_frame.hpp"
#include "can/messages.hpp"
#include "common/math_double.hpp"
#include "kinematics/linkage.hpp"
#include "module/interfaces.hpp"
#include "module/module.hpp"
#include "tables/corner_tables.hpp"

namespace fake_bus {

using kingpin::can::CanFrame;
using kingpin::can::Corner;

class RecordingSink final : public kingpin::module::FrameSink {
 public:
  bool send(const CanFrame& frame) override;

  std::vector<CanFrame> frames;  // every frame taken, in order
  bool refuse = false;           // true: send() returns false, records nothing
  uint32_t refused = 0;          // frames refused

  size_t count(uint32_t id) const;
  std::vector<CanFrame> with_id(uint32_t id) const;
};

class ManualClock final : public kingpin::module::Clock {
 public:
  uint64_t now_us() const override { return now; }
  void advance_us(uint64_t us) { now += us; }
  void advance_ms(uint64_t ms) { now += ms * 1000u; }
  uint64_t now = 5000000;  // an arbitrary, non-zero start
};

// --- reference codec (from the spec text only) ---------------------------------

// Intel: bit k of the payload is bit (k % 8) of byte k / 8; a signal's start
// bit is its least significant bit.
uint32_t ref_get(const uint8_t (&data)[8], int start, int length);
int32_t ref_get_signed(const uint8_t (&data)[8], int start, int length);
void ref_put(uint8_t (&data)[8], int start, int length, uint32_t value);

// CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xor-out 0xFF), table-driven.
uint8_t ref_crc8(const uint8_t* bytes, size_t count);
// Over (id & 0xFF, (id >> 8) & 0xFF, data[0..6]).
uint8_t ref_e2e_crc(uint32_t id, const uint8_t (&data)[8]);
bool ref_e2e_ok(const CanFrame& f);
uint8_t ref_counter(const CanFrame& f);

// A RideHeight_xx / RackPosition frame: value raw (0.01 mm) at 0|16 signed,
// status at 16|8, counter at 48|4, CRC in byte 7; DLC 8.
CanFrame ref_sensor_frame(uint32_t id, int32_t raw, uint8_t status, uint8_t counter);

struct AlignmentMsg {
  int32_t camber_raw, toe_raw, caster_raw;
  double camber_deg, toe_deg, caster_deg;  // raw x 0.001 / 0.002 / 0.001
  uint8_t counter;
  bool valid, sensor_fault, clamped, rack_stale;
};
struct SteeringMsg {
  int32_t kpi_raw, scrub_raw, trail_raw;
  double kpi_deg, scrub_mm, trail_mm;  // raw x 0.001 / 0.01 / 0.01
  uint8_t counter;
  bool valid;
};
struct StatusMsg {
  uint8_t crc_errors, counter_errors, timeouts, dropped;
  uint16_t geometry_id;
  uint8_t counter;
  uint8_t state;  // 0 starting, 1 running, 2 degraded, 3 not configured
};
AlignmentMsg decode_alignment(const CanFrame& f);
SteeringMsg decode_steering(const CanFrame& f);
StatusMsg decode_status(const CanFrame& f);

// --- geometry ------------------------------------------------------------------

struct FsSetup {
  kingpin::tables::CornerTables front;     // examples/fs_front.toml, steered
  kingpin::tables::CornerTables rear;      // examples/fs_rear.toml, steered = false
  kingpin::Linkage<double> front_linkage;  // the double engine's models
  kingpin::Linkage<double> rear_linkage;
  double travel_min, travel_max;  // front [tables] travel
  double rack_min, rack_max;      // front [tables] rack
  double rear_travel_min, rear_travel_max;
  uint16_t geometry_id;
};
// Built on first use (the tables take a while), then shared; fails the
// calling test if a file does not configure.
const FsSetup& fs_setup();

// The double engine's (exact) alignment at (travel, rack), marched from design.
struct Exact {
  double camber_deg, toe_deg, caster_deg, kpi_deg, scrub_mm, trail_mm;
};
Exact exact(const kingpin::Linkage<double>& k, double travel, double rack);

// --- the module on a fake bus ---------------------------------------------------

constexpr uint32_t kRideHeight = 0x120;
constexpr uint32_t kRack = 0x130;
constexpr uint32_t kAlignment = 0x220;
constexpr uint32_t kSteering = 0x230;
constexpr uint32_t kStatus = 0x2F0;

inline uint32_t id_of(uint32_t base, Corner c) { return base + static_cast<uint32_t>(c); }
int32_t raw_mm(double mm);  // to 0.01 mm, nearest

class Rig {
 public:
  Rig() : module(sink, clock) {}
  // FL front, FR front (mirrored: the same tables), RL, RR rear.
  void configure_all();

  // Sends a sensor frame with the ID's next alive counter.
  void sensor(uint32_t id, int32_t raw, uint8_t status = 0);
  void rack(double mm, uint8_t status = 0) { sensor(kRack, raw_mm(mm), status); }
  void travel(Corner c, double mm, uint8_t status = 0) {
    sensor(id_of(kRideHeight, c), raw_mm(mm), status);
  }
  uint8_t& next_counter(uint32_t id) { return counters_[id & 0x7FFu]; }

  // Advances the clock by `ms`, calling tick() every `step_ms` (and once at
  // the end of each step).
  void run_ms(uint64_t ms, uint64_t step_ms = 10);

  RecordingSink sink;
  ManualClock clock;
  kingpin::module::Module module;

 private:
  uint8_t counters_[0x800] = {};
};

}  // namespace fake_bus
