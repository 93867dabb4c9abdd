// A wheel on the ground of a vehicle pose, which roll and pitch tilt
// against the body (docs/conventions.md, "Vehicle characteristics"): its
// contact patch is its lowest point along the ground's normal n (for a
// rigid disc of the loaded radius, CP = WC + R (-n + (n.s) s) / q with
// q = sqrt(1 - (n.s)^2); kinematics/contact_point.hpp), and scrub and
// trail are where the steering axis meets the ground plane through it,
// measured in that plane:
//   scrub, trail                 along the ground's outboard and forward
//                                axes (f: the body's x laid on the ground;
//                                outboard: n x f, in the corner's frame)
//   scrub_heading, trail_heading along the wheel's own outboard direction
//                                in the ground and its heading
// The instant centres are cut at that contact patch. Everything else (the
// wheel's angles, positions) stays the corner's, body-relative. At zero
// roll and pitch all of it is the corner's own to the bit.
#pragma once

#include "kinematics/characteristics.hpp"
#include "vehicle/car.hpp"
#include "vehicle/ground_frame.hpp"

namespace kingpin::host {

// Templated on the car's number type (vehicle/car.hpp): the definitions are
// in wheel_on_ground_impl.hpp, instantiated for double in the .cpp.

// The ground's unit normal and forward axis in a corner's frame.
template <typename T>
struct CornerGroundTpl {
  Vec3<T> normal;
  Vec3<T> forward;
};
using CornerGround = CornerGroundTpl<double>;

template <typename T>
CornerGroundTpl<T> corner_ground(const CornerModelTpl<T>& m, const GroundFrameTpl<T>& ground);

// The contact patch (corner frame) of pose p on a ground of corner-frame
// normal `up`.
template <typename T>
Vec3<T> ground_contact_point(const Linkage<T>& k, const Pose<T>& p, const Vec3<T>& up);

// A contact patch's height along the body-frame normal n, its design
// offset from the ground taken off (what must be equal across an axle).
template <typename T>
T ground_height(const CornerModelTpl<T>& m, const Vec3<T>& contact_point, const Vec3<T>& n);

// d(height)/d(travel) at pose p, rack fixed, exact (kinematics/travel_rate.hpp):
//   n.dWC + R (n.s)(n.ds) / q
// (the patch slides round the wheel, but only along the ground, so its
// height moves as the wheel's lowest point does). False where the linkage
// locks.
template <typename T>
bool ground_height_rate(const Linkage<T>& k, const Pose<T>& p, const T& rack, const Vec3<T>& up,
                        T& rate);

// The corner's characteristics at pose p on the ground `g`.
template <typename T>
Characteristics<T> ground_characteristics(const Linkage<T>& k, const Pose<T>& p, const Target<T>& t,
                                          const CornerGroundTpl<T>& g);

}  // namespace kingpin::host
