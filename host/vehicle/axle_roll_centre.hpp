// An axle's kinematic roll centre at a pose: in the body's front view (its
// y-z plane), where the two sides' lines from the contact patch toward the
// front-view instant centre cross (a side whose arms are parallel in front
// view has no IC: its line runs from the contact patch parallel to the
// arms). It moves sideways in roll. When the two lines coincide (a
// parallelogram axle at rest: both on the ground) it is taken on the car's
// centre plane; when they are parallel and apart, or a line is undefined,
// there is none.
#pragma once

#include <optional>

#include "common/math_double.hpp"
#include "kinematics/characteristics.hpp"
#include "vehicle/car.hpp"
#include "vehicle/ground_frame.hpp"

namespace kingpin::host {

struct AxleRollCentre {
  std::optional<double> height;   // mm above the ground, along its normal
  std::optional<double> lateral;  // mm, body y: + left of the centre plane
};

// `left`/`right`: the axle's two corners' characteristics at the pose;
// `ground_height`: the ground's height along the normal (wheel_on_ground.hpp).
AxleRollCentre axle_roll_centre(const AxleModel& axle, const Characteristics<double>& left,
                                const Characteristics<double>& right, const GroundFrame& ground,
                                double ground_height);

}  // namespace kingpin::host
