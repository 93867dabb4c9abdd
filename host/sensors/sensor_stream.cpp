#include "sensors/sensor_stream.hpp"

#include <cctype>
#include <cmath>

#include "can/messages.hpp"
#include "common/input_error.hpp"

namespace kingpin::host {

const uint32_t kSlotIds[kSensorSlots] = {can::kRackPositionId, can::kRideHeightId + 0,
                                         can::kRideHeightId + 1, can::kRideHeightId + 2,
                                         can::kRideHeightId + 3};
const char* const kSlotNames[kSensorSlots] = {"RACK", "FL", "FR", "RL", "RR"};

namespace {

// splitmix64: a small, well-mixed, reproducible generator.
uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

__extension__ typedef unsigned __int128 Wide;

// floor(a * b / c) for a <= c, without overflow.
uint64_t mul_div(uint64_t a, uint64_t b, uint64_t c) {
  return static_cast<uint64_t>((static_cast<Wide>(a) * b) / c);
}

}  // namespace

int parse_sensor_slot(const std::string& name) {
  std::string upper;
  for (char c : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (int i = 0; i < kSensorSlots; ++i)
    if (upper == kSlotNames[i]) return i;
  throw InputError("--stall " + name + ": expected FL, FR, RL, RR or RACK");
}

std::optional<int32_t> sensor_raw(double mm) {
  if (!std::isfinite(mm)) return std::nullopt;
  const double scaled = mm * can::signal::kTravel.factor_den / can::signal::kTravel.factor_num;
  if (scaled > 40000.0 || scaled < -40000.0) return std::nullopt;
  const long long raw = std::llround(scaled);
  if (raw > INT16_MAX || raw <= can::kNotAvailable) return std::nullopt;
  return static_cast<int32_t>(raw);
}

std::vector<PlannedFault> plan_faults(uint64_t frames, uint64_t corrupt, uint64_t drop,
                                      std::optional<uint64_t> seed) {
  const uint64_t total = corrupt + drop;
  std::vector<PlannedFault> out;
  if (total == 0) return out;
  if (total > frames)
    throw InputError("--corrupt " + std::to_string(corrupt) + " and --drop " +
                     std::to_string(drop) + ": more faults than the " + std::to_string(frames) +
                     " frames to send");
  uint64_t state = seed ? *seed : 0;
  out.reserve(total);
  for (uint64_t j = 0; j < total; ++j) {
    const uint64_t lo = mul_div(j, frames, total);
    const uint64_t hi = mul_div(j + 1, frames, total);  // > lo since frames >= total
    const uint64_t width = hi - lo;
    // The middle of the slice, moved on one frame per fault so that faults
    // a whole number of cycles apart do not all hit the same sensor.
    const uint64_t at = lo + (seed ? next_random(state) % width : (width / 2 + j) % width);
    // Bresenham: corruptions spread evenly among the faults.
    const bool is_corrupt = mul_div(j + 1, corrupt, total) > mul_div(j, corrupt, total);
    out.push_back({at, is_corrupt ? Fault::corrupt : Fault::drop});
  }
  return out;
}

StreamCounts run_sensor_stream(uint64_t cycles, const CycleSource& source, const FaultOptions& o,
                               const std::function<bool(const StreamFrame&)>& emit) {
  // The frames to send: every slot of every cycle but the stalled sensor's
  // from its stall on.
  uint64_t candidates = 0;
  for (uint64_t k = 0; k < cycles; ++k) {
    const bool stalled = o.stall_slot >= 0 && source(k).time_us >= o.stall_us;
    candidates += stalled ? kSensorSlots - 1 : kSensorSlots;
  }
  const std::vector<PlannedFault> plan = plan_faults(candidates, o.corrupt, o.drop, o.seed);
  size_t next_fault = 0;
  uint64_t index = 0;  // among the frames to send
  uint8_t counter[kSensorSlots] = {};
  StreamCounts n;
  for (uint64_t k = 0; k < cycles; ++k) {
    const SensorCycle c = source(k);
    ++n.cycles;
    for (int slot = 0; slot < kSensorSlots; ++slot) {
      if (slot == o.stall_slot && c.time_us >= o.stall_us) {
        ++n.stalled;
        continue;
      }
      const int32_t raw = c.raw[slot];
      const uint8_t status = raw == can::kNotAvailable ? can::kStatusNotAvailable : can::kStatusOk;
      StreamFrame f = {c.time_us, can::encode_sensor(kSlotIds[slot], raw, status, counter[slot]),
                       slot, false};
      counter[slot] = static_cast<uint8_t>((counter[slot] + 1) & 0x0Fu);
      const bool faulty = next_fault < plan.size() && plan[next_fault].frame == index;
      const Fault fault = faulty ? plan[next_fault].fault : Fault::corrupt;
      if (faulty) ++next_fault;
      ++index;
      if (faulty && fault == Fault::drop) {
        ++n.dropped;
        continue;
      }
      if (faulty) {
        f.frame.data[7] = static_cast<uint8_t>(~f.frame.data[7]);
        f.corrupted = true;
        ++n.corrupted;
      }
      ++n.written;
      if (!emit(f)) return n;
    }
  }
  return n;
}

}  // namespace kingpin::host
