// Anti-dive, anti-lift and anti-squat % of an axle from its side-view
// instant centres (Milliken & Milliken, Race Car Vehicle Dynamics, ch. 17):
//   anti % = 100 * share * tan(theta) * wheelbase / cg_height
// share: the axle's fraction of the braking (anti-dive front, anti-lift
// rear) or drive force (anti-lift front, anti-squat rear); theta: the slope,
// relative to the ground, of the line from the reference point to the side
// view IC, rising toward the car's middle (toward the rear for the front
// axle, toward the front for the rear). The reference point is the contact
// patch when the torque is reacted at the wheel (outboard brakes, hub
// motors) and the wheel centre when the body reacts it (inboard brakes,
// a chassis-mounted drive with half-shafts). Arms parallel in side view:
// the line runs parallel to them. Each side's value; the axle's is their
// mean. Undefined (empty) where the share is 0 or the line is vertical.
#pragma once

#include <optional>

#include "kinematics/characteristics.hpp"
#include "vehicle/car.hpp"
#include "vehicle/ground_frame.hpp"

namespace kingpin::host {

// Templated on the car's number type: defined in anti_geometry_impl.hpp,
// instantiated for double in the .cpp.

// One side's value; `at` says where the torque is reacted.
template <typename T>
std::optional<T> side_anti_pct(const CornerModelTpl<T>& m, const Characteristics<T>& c, Axle axle,
                               Mount at, const T& share, const VehicleDataTpl<T>& car,
                               const GroundFrameTpl<T>& ground);

// The axle's: the mean of its two sides'.
template <typename T>
std::optional<T> axle_anti_pct(const AxleModelTpl<T>& axle, const Characteristics<T>& left,
                               const Characteristics<T>& right, Axle which, Mount at,
                               const T& share, const VehicleDataTpl<T>& car,
                               const GroundFrameTpl<T>& ground);

}  // namespace kingpin::host
