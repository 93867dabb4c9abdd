// The definitions of wheel_on_ground.hpp's templates, for a number type
// other than double (wheel_on_ground.cpp instantiates double).
#pragma once

#include "kinematics/contact_point.hpp"
#include "kinematics/number_traits.hpp"
#include "kinematics/travel_rate.hpp"
#include "vehicle/wheel_on_ground.hpp"

namespace kingpin::host {

template <typename T>
CornerGroundTpl<T> corner_ground(const CornerModelTpl<T>& m, const GroundFrameTpl<T>& ground) {
  return {m.to_corner_direction(ground.normal), m.to_corner_direction(ground.forward)};
}

template <typename T>
Vec3<T> ground_contact_point(const Linkage<T>& k, const Pose<T>& p, const Vec3<T>& up) {
  return contact_point_along(wheel_centre_of(k, p), spin_axis_of(k, p), k.geometry.wheel_radius,
                             up);
}

template <typename T>
T ground_height(const CornerModelTpl<T>& m, const Vec3<T>& cp, const Vec3<T>& n) {
  return n.x * (cp.z + m.forward) + n.y * (m.side * (cp.x + m.lateral)) +
         n.z * (cp.y - m.ground_offset);
}

template <typename T>
bool ground_height_rate(const Linkage<T>& k, const Pose<T>& p, const T& rack, const Vec3<T>& up,
                        T& rate) {
  Vec3<T> d_wc{}, d_spin{};
  if (!wheel_rates(k, p, rack, d_wc, d_spin)) return false;
  const T c = dot(up, spin_axis_of(k, p));
  rate =
      dot(up, d_wc) + k.geometry.wheel_radius * c * dot(up, d_spin) / Math<T>::sqrt(T(1) - c * c);
  return true;
}

template <typename T>
Characteristics<T> ground_characteristics(const Linkage<T>& k, const Pose<T>& p, const Target<T>& t,
                                          const CornerGroundTpl<T>& g) {
  const Vec3<T>& n = g.normal;
  const Vec3<T>& f = g.forward;
  Alignment<T> a = alignment(k, p);
  const Vec3<T> s = spin_axis_of(k, p);
  const Vec3<T> cp = contact_point_along(a.wheel_centre, s, k.geometry.wheel_radius, n);
  a.contact_point = cp;
  // Where the steering axis meets the ground plane through cp.
  const Vec3<T> kp = p.ubj - p.lbj;
  const T along = dot(n, cp - p.lbj) / dot(n, kp);
  const Vec3<T> ground_point = p.lbj + along * kp;
  // Outboard in the ground: n x f, in the corner's own coordinates (a
  // right corner's are mirrored, so this is outboard for it too).
  const Vec3<T> outboard = cross(n, f);
  a.scrub_mm = dot(cp - ground_point, outboard);
  a.trail_mm = dot(ground_point - cp, f);
  Characteristics<T> c = characteristics_at(k, p, t, a);
  // The wheel's outboard direction in the ground is (a_s, b_s) / q on the
  // ground's (outboard, forward) axes, its heading (-b_s, a_s) / q.
  const T a_s = dot(s, outboard);
  const T b_s = dot(s, f);
  const T q = Math<T>::sqrt(a_s * a_s + b_s * b_s);
  c.scrub_heading_mm = (c.scrub_mm * a_s - c.trail_mm * b_s) / q;
  c.trail_heading_mm = (c.scrub_mm * b_s + c.trail_mm * a_s) / q;
  return c;
}

}  // namespace kingpin::host
