// The ground as the body sees it at a pose: its unit normal n (up), and its
// forward and left unit directions f and l (the body's x laid on the
// ground, and n x f).
#pragma once

#include "kinematics/vec3.hpp"
#include "model/kinematics_cast.hpp"

namespace kingpin::host {

template <typename T>
struct GroundFrameTpl {
  Vec3<T> normal;
  Vec3<T> forward;
  Vec3<T> left;

  // Each number by static_cast<U>.
  template <typename U>
  GroundFrameTpl<U> cast() const {
    return {kinematics_cast::vec<U>(normal), kinematics_cast::vec<U>(forward),
            kinematics_cast::vec<U>(left)};
  }
};
using GroundFrame = GroundFrameTpl<double>;

// The body rolled by `roll_deg` (ISO 8855: + puts the right side down) and
// pitched by `pitch_deg` (+ nose down) relative to the ground, in that
// order (Tait-Bryan z-y'-x'', no yaw): the ground's normal in the body
// frame is (-sin pitch, sin roll cos pitch, cos roll cos pitch). In double
// whatever the car's number type: roll and pitch are inputs
// (VehicleInputs), not the design's, so they carry no derivative.
GroundFrame ground_frame(double roll_deg, double pitch_deg);

}  // namespace kingpin::host
