// The canned sensor sequence the image feeds its module: 1.8 s of the five
// sensors (four ride heights at 100 Hz, the rack at 100 Hz), sweeping past
// the table domain, with one of each bad frame, a ride-height sensor that
// goes silent, a rack that drops out and comes back, and a final 100 ms at
// the design position. Every frame carries what the module must do with it,
// from the module's documented behaviour, so the run can check itself.
#pragma once

#include <stdint.h>

#include "can/can_frame.hpp"

namespace image {

constexpr uint32_t kDurationMs = 1800;
constexpr uint32_t kTickMs = 10;  // the module ticks every 10 ms, as the bridge does

// Phases (ms).
constexpr uint32_t kRearRightSilentFromMs = 1000;  // RR's sensor stops for good
constexpr uint32_t kRackSilentFromMs = 1300;       // the rack sensor stops ...
constexpr uint32_t kRackBackAtMs = 1500;           // ... and comes back
constexpr uint32_t kDesignFromMs = 1700;           // every input at 0 from here

enum class Fate : uint8_t {
  answered,        // a ride height: Alignment + SteeringAxis of its corner follow
  answered_fault,  // a ride height reporting a sensor fault: answered, SensorFault set
  rack,            // an accepted rack position: nothing sent
  rejected,        // refused (DLC, CRC, repeated counter, not available): nothing sent
  ignored,         // not for this module: nothing sent
};

struct Scripted {
  kingpin::can::CanFrame frame;
  Fate fate;
  int32_t raw;  // Travel or Rack as sent, 0.01 mm
};

constexpr int kMaxFramesPerMs = 2;

// The frames on the bus during millisecond `ms`, in order; returns how many.
int frames_at(uint32_t ms, Scripted (&out)[kMaxFramesPerMs]);

// What the whole sequence must leave in the module's counters.
struct Totals {
  uint32_t rejected_dlc;
  uint32_t rejected_crc;
  uint32_t rejected_counter;
  uint32_t rejected_not_available;
  uint32_t ignored;
  uint32_t lost;      // alive-counter gap
  uint32_t timeouts;  // RR, and the rack once
};
constexpr Totals kTotals = {1, 1, 1, 1, 1, 2, 2};

}  // namespace image
