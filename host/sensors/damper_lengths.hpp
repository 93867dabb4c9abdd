// Damper-potentiometer streams for `kingpin sensors --damper SLOT=FILE`:
// a corner's RideHeight Travel signal rewritten as its damper's length
// change from design (longer positive, 0.01 mm), the exact double engine's
// at the wheel travel the stream would otherwise carry, and at the rack
// (mirrored for a right corner, as the module sees it; none for a corner
// without a [rack] table).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "common/math_double.hpp"
#include "kinematics/linkage.hpp"
#include "model/geometry_file.hpp"
#include "sensors/sensor_stream.hpp"

namespace kingpin::host {

class DamperLengths {
 public:
  // `slot` (1..4: FL..RR, kSlotNames order) carries the damper length of
  // `design`; InputError (naming what `source` gives) without a [damper]
  // table, when the design cannot be solved, or for the rack.
  void add(int slot, const CornerDesign& design, const SourceMap& source);
  bool empty() const;

  // Rewrites the Travel raws of the damper slots of `c` (not-available
  // values stay so). InputError when a pose cannot be solved or a length
  // lies outside the signal's range, naming the slot and the time.
  void convert(SensorCycle& c);

 private:
  struct Corner {
    std::string path;
    Linkage<double> linkage{};
    bool steered = false;
    double design_length = 0.0;
    Pose<double> pose{};  // the last solved pose, the next solve's start
    Target<double> at{0.0, 0.0};
  };
  std::array<std::shared_ptr<Corner>, kSensorSlots> corners_{};
};

// "FL=front.toml" -> slot and path; InputError otherwise.
std::pair<int, std::string> parse_damper_option(const std::string& text);

}  // namespace kingpin::host
