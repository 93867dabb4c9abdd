#include "sensors/damper_lengths.hpp"

#include <cmath>
#include <cstdio>

#include "can/messages.hpp"
#include "common/input_error.hpp"
#include "common/printf_string.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/solver.hpp"

namespace kingpin::host {

std::pair<int, std::string> parse_damper_option(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq + 1 == text.size())
    throw InputError("--damper " + text + ": expected SLOT=GEOMETRY.toml, e.g. FL=front.toml");
  const std::string name = text.substr(0, eq);
  for (int i = 1; i < kSensorSlots; ++i)
    if (name == kSlotNames[i]) return {i, text.substr(eq + 1)};
  throw InputError("--damper " + text + ": expected FL, FR, RL or RR before '='");
}

void DamperLengths::add(int slot, const CornerDesign& design, const SourceMap& source) {
  if (slot < 1 || slot >= kSensorSlots)
    throw InputError("--damper: only FL, FR, RL and RR have dampers");
  if (!design.geometry.has_damper)
    throw InputError(source.path + ": --damper " + kSlotNames[slot] +
                     ": the geometry has no [damper] table to take the length from");
  auto c = std::make_shared<Corner>();
  c->path = source.path;
  c->linkage = build_linkage(design, source);
  c->steered = design.steered;
  c->pose = design_pose(c->linkage);
  c->design_length = damper_length(c->linkage, c->pose);
  corners_[static_cast<size_t>(slot)] = c;
}

bool DamperLengths::empty() const {
  for (const auto& c : corners_)
    if (c) return false;
  return true;
}

void DamperLengths::convert(SensorCycle& cycle) {
  const int32_t rack_raw = cycle.raw[0];
  for (int slot = 1; slot < kSensorSlots; ++slot) {
    const std::shared_ptr<Corner>& c = corners_[static_cast<size_t>(slot)];
    int32_t& raw = cycle.raw[slot];
    if (!c || raw == can::kNotAvailable) continue;
    const bool right = slot == 2 || slot == 4;  // FR, RR see the rack mirrored
    double rack = 0.0;
    if (c->steered && rack_raw != can::kNotAvailable) rack = (right ? -rack_raw : rack_raw) * 0.01;
    const Target<double> to = {raw * 0.01, rack};
    const std::string when =
        printf_string("%s at t = %.6f s (travel %.2f mm, rack %.2f mm)", kSlotNames[slot],
                      static_cast<double>(cycle.time_us) * 1e-6, to.travel, to.rack);
    Pose<double> p = c->pose;
    if (march(c->linkage, p, c->at, to).status != SolveStatus::ok)
      throw InputError(c->path + ": --damper " + when + ": the linkage cannot reach that pose");
    c->pose = p;
    c->at = to;
    const std::optional<int32_t> length =
        sensor_raw(damper_length(c->linkage, p) - c->design_length);
    if (!length)
      throw InputError(
          c->path + ": --damper " + when +
          ": the damper's length change is outside the signal's range -327.67..327.67 mm");
    raw = *length;
  }
}

}  // namespace kingpin::host
