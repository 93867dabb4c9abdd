// The frames `kingpin sensors` sends: one cycle per time step, each the
// rack (0x130) first, so that a cycle's ride-height frames meet a rack
// value of the same instant, then RideHeight FL, FR, RL, RR (0x120..0x123);
// alive counters +1 mod 16 per message ID; the CRC from the core's
// can::encode_sensor. Fault injection for testing receivers:
//   - corrupt N / drop N: N frames each, spread evenly over the frames that
//     are sent (one fault per equal slice of them, corruptions and drops
//     interleaved, never both on one frame). A corrupted frame carries its
//     proper counter and a CRC byte with every bit flipped; a dropped frame
//     is not sent but its counter still advances, so receivers see a jump.
//     Without a seed the j-th fault sits j frames (mod the slice's width)
//     past the middle of its slice, so that successive faults hit different
//     sensors; with one, at a pseudo-random frame of it (reproducible).
//   - stall: one sensor sends nothing from a time on.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "can/can_frame.hpp"

namespace kingpin::host {

constexpr int kSensorSlots = 5;
extern const uint32_t kSlotIds[kSensorSlots];       // 0x130, 0x120, 0x121, 0x122, 0x123
extern const char* const kSlotNames[kSensorSlots];  // RACK, FL, FR, RL, RR

// "FL", "FR", "RL", "RR" or "RACK" (any case) -> slot; InputError otherwise.
int parse_sensor_slot(const std::string& name);

// Physical mm to the Travel/Rack signal's raw value (0.01 mm, to the
// nearest); nullopt outside -327.67..327.67 mm (raw -32768 means not available).
std::optional<int32_t> sensor_raw(double mm);

struct SensorCycle {
  uint64_t time_us;
  int32_t raw[kSensorSlots];  // slot order; can::kNotAvailable: "not available" (status 255)
};

enum class Fault : uint8_t { corrupt, drop };
struct PlannedFault {
  uint64_t frame;  // index among the frames to send
  Fault fault;
};

// `corrupt` + `drop` faults over `frames` frames (their sum must not
// exceed `frames`), sorted by frame.
std::vector<PlannedFault> plan_faults(uint64_t frames, uint64_t corrupt, uint64_t drop,
                                      std::optional<uint64_t> seed);

struct FaultOptions {
  uint64_t corrupt = 0;
  uint64_t drop = 0;
  int stall_slot = -1;    // -1: none
  uint64_t stall_us = 0;  // frames at or after this time are not sent
  std::optional<uint64_t> seed;
};

struct StreamFrame {
  uint64_t time_us;
  can::CanFrame frame;
  int slot;
  bool corrupted;
};

struct StreamCounts {
  uint64_t cycles = 0;
  uint64_t written = 0;  // frames emitted, corrupted ones included
  uint64_t corrupted = 0;
  uint64_t dropped = 0;
  uint64_t stalled = 0;  // frames the stalled sensor did not send
};

using CycleSource = std::function<SensorCycle(uint64_t index)>;

// Emits the frames of `cycles` cycles in order; `emit` returns false to stop
// early. Throws InputError when the faults outnumber the frames to send.
StreamCounts run_sensor_stream(uint64_t cycles, const CycleSource& source,
                               const FaultOptions& faults,
                               const std::function<bool(const StreamFrame&)>& emit);

}  // namespace kingpin::host
