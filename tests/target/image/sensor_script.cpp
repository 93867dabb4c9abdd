#include "sensor_script.hpp"

#include "can/messages.hpp"

namespace image {
namespace {

using kingpin::can::CanFrame;
using kingpin::can::encode_sensor;
using kingpin::can::kRackPositionId;
using kingpin::can::kRideHeightId;

constexpr int32_t kTravelSweep = 7000;  // +-70 mm: beyond the +-60 mm domain
constexpr int32_t kRackSweep = 2500;    // +-25 mm: beyond the +-20 mm domain
constexpr uint32_t kTravelPeriodMs[4] = {600, 700, 900, 1100};
constexpr uint32_t kRackPeriodMs = 800;

// Ride heights go out 2, 4, 6, 8 ms into each 10 ms cycle, the rack at 0;
// the bad frames at 5, where nothing else is sent.
constexpr uint32_t kRideHeightSlot[4] = {2, 4, 6, 8};

// A triangle wave from -amplitude to +amplitude, starting at 0 and rising.
int32_t triangle(uint32_t ms, uint32_t period, int32_t amplitude) {
  const int64_t a = amplitude;
  const int64_t x = 4 * a * static_cast<int64_t>(ms % period) / period;  // 0 .. 4a
  return static_cast<int32_t>(x <= a ? x : (x <= 3 * a ? 2 * a - x : x - 4 * a));
}

uint8_t counter_of(uint32_t index) { return static_cast<uint8_t>(index & 0xFu); }

int32_t travel_of(int corner, uint32_t ms) {
  if (ms >= kDesignFromMs) return 0;
  return triangle(ms + 97u * static_cast<uint32_t>(corner), kTravelPeriodMs[corner], kTravelSweep);
}

int32_t rack_of(uint32_t ms) {
  return ms >= kDesignFromMs ? 0 : triangle(ms, kRackPeriodMs, kRackSweep);
}

// Alive counter of a ride-height frame: one per cycle, except that FR's
// skips two from 0.8 s (two frames lost).
uint8_t ride_height_counter(int corner, uint32_t ms) {
  const uint32_t index = ms / 10 + (corner == 1 && ms >= 800 ? 2u : 0u);
  return counter_of(index);
}

CanFrame ride_height(int corner, uint32_t ms, uint8_t status = kingpin::can::kStatusOk) {
  return encode_sensor(kRideHeightId + static_cast<uint32_t>(corner), travel_of(corner, ms), status,
                       ride_height_counter(corner, ms));
}

struct Output {
  Scripted (&out)[kMaxFramesPerMs];
  int n = 0;
  void add(const CanFrame& f, Fate fate, int32_t raw) { out[n++] = {f, fate, raw}; }
};

void periodic(uint32_t ms, Output& o) {
  const uint32_t slot = ms % 10;
  if (slot == 0 && !(ms >= kRackSilentFromMs && ms < kRackBackAtMs)) {
    const int32_t r = rack_of(ms);
    o.add(encode_sensor(kRackPositionId, r, kingpin::can::kStatusOk, counter_of(ms / 10)),
          Fate::rack, r);
  }
  for (int c = 0; c < 4; ++c) {
    if (slot != kRideHeightSlot[c]) continue;
    if (c == 3 && ms >= kRearRightSilentFromMs) continue;
    if (c == 3 && ms == 608) {  // RR: value not available
      o.add(encode_sensor(kRideHeightId + 3, kingpin::can::kNotAvailable, kingpin::can::kStatusOk,
                          ride_height_counter(3, ms)),
            Fate::rejected, kingpin::can::kNotAvailable);
    } else if (c == 0 && ms == 702) {  // FL: the sensor reports a fault
      o.add(ride_height(0, ms, 1), Fate::answered_fault, travel_of(0, ms));
    } else {
      o.add(ride_height(c, ms), Fate::answered, travel_of(c, ms));
    }
  }
}

// One of each frame the module must refuse or ignore, 5 ms into a cycle.
void bad(uint32_t ms, Output& o) {
  switch (ms) {
    case 205: {  // FL with seven data bytes
      CanFrame f = ride_height(0, 202);
      f.dlc = 7;
      o.add(f, Fate::rejected, 0);
      break;
    }
    case 305: {  // FR with a flipped payload bit: its CRC no longer matches
      CanFrame f = ride_height(1, 304);
      f.data[0] = static_cast<uint8_t>(f.data[0] ^ 0x01u);
      o.add(f, Fate::rejected, 0);
      break;
    }
    case 405:  // RL's frame of 396 again: a repeated alive counter
      o.add(ride_height(2, 396), Fate::rejected, 0);
      break;
    case 505:  // a fifth "corner": not a frame this module takes
      o.add(encode_sensor(kRideHeightId + 4, 0, kingpin::can::kStatusOk, 0), Fate::ignored, 0);
      break;
    default:
      break;
  }
}

}  // namespace

int frames_at(uint32_t ms, Scripted (&out)[kMaxFramesPerMs]) {
  Output o{out};
  periodic(ms, o);
  bad(ms, o);
  return o.n;
}

}  // namespace image
