// One pose of the whole car: the motion inputs, solving both axles to them
// (axle_solve.hpp), and everything reported of the solved pose.
//
// Motions (docs/conventions.md, "Vehicle motions"): the body is rolled and
// pitched relative to the ground (ground_frame.hpp); each axle's contact
// patches stay on the ground and its mean wheel travel is
//   heave + (x_axle - x_cg) tan(pitch)
// so heave is the mean wheel travel at the CG's longitudinal position and
// pitch turns the body about the lateral line there.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "common/math_double.hpp"
#include "kinematics/characteristics.hpp"
#include "vehicle/axle_solve.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// Roll and pitch are taken within +-45 deg. Far beyond any car's travel (at
// 45 deg a 1.2 m track needs +-600 mm of wheel travel), and the range where
// the motions mean what they say: the ground stays below the body (its
// normal's up part cos(roll) cos(pitch) >= 0.5), so a wheel's lowest point
// along the normal is the one that can touch it, and tan(pitch) in the
// axles' mean travel stays finite. Beyond 90 deg the "ground" would lie
// above the car and the equations still have solutions (180 deg is the
// design upside down): refused, not solved.
inline constexpr double kMaxBodyAngleDeg = 45.0;

struct VehicleInputs {
  double heave_mm = 0.0;   // body down (bump) +
  double roll_deg = 0.0;   // ISO 8855: right side down +
  double pitch_deg = 0.0;  // nose down +
  double rack_mm = 0.0;    // along [front.rack] axis
};

// "heave 0.00 mm, roll 2.00 deg, pitch 0.00 deg, rack 0.00 mm"
std::string describe(const VehicleInputs& in);

struct VehicleState {
  std::array<AxleState, 2> axle;  // front, rear (absent: unused)
};

VehicleState design_state(const Car& car);

// The axle's mean wheel travel for the inputs.
double axle_mean_travel(const Car& car, Axle a, const VehicleInputs& in);

// From the solved `state` (the warm start) to `in`. UnreachableError when a
// wheel cannot get there.
void solve_pose(const Car& car, const VehicleInputs& in, VehicleState& state);

struct CornerValues {
  Target<double> target;          // the corner's own travel and rack
  Characteristics<double> c;      // as `kingpin sweep` reports them
  int iterations = 0;             // corner Newton iterations for this pose
  double camber_ground_deg = 0.0; // camber relative to the ground
};

struct AxleValues {
  std::optional<double> rc_height_mm;
  std::optional<double> rc_lateral_mm;
  std::optional<double> track_mm;
  std::optional<double> ackermann_pct;    // front only
  std::optional<double> anti_brake_pct;   // anti-dive (front), anti-lift (rear)
  std::optional<double> anti_drive_pct;   // anti-lift (front), anti-squat (rear)
};

struct VehicleRow {
  int step = 0;
  VehicleInputs in;
  std::optional<double> steering_wheel_deg;  // with [vehicle] rack_ratio
  std::array<std::optional<CornerValues>, 4> corner;  // FL, FR, RL, RR
  std::array<AxleValues, 2> axle;                     // front, rear
};

// Everything reported of the pose `state` solved for `in`.
VehicleRow evaluate(const Car& car, int step, const VehicleInputs& in, const VehicleState& state);

}  // namespace kingpin::host
