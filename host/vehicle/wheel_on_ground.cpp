#include "vehicle/wheel_on_ground.hpp"

#include <cmath>

#include "kinematics/contact_point.hpp"
#include "kinematics/travel_rate.hpp"

namespace kingpin::host {

CornerGround corner_ground(const CornerModel& m, const GroundFrame& ground) {
  return {m.to_corner_direction(ground.normal), m.to_corner_direction(ground.forward)};
}

Vec3<double> ground_contact_point(const Linkage<double>& k, const Pose<double>& p, const Vec3<double>& up) {
  return contact_point_along(wheel_centre_of(k, p), spin_axis_of(k, p), k.geometry.wheel_radius, up);
}

double ground_height(const CornerModel& m, const Vec3<double>& cp, const Vec3<double>& n) {
  return n.x * (cp.z + m.forward) + n.y * (m.side * (cp.x + m.lateral)) + n.z * (cp.y - m.ground_offset);
}

bool ground_height_rate(const Linkage<double>& k, const Pose<double>& p, double rack,
                        const Vec3<double>& up, double& rate) {
  Vec3<double> d_wc{}, d_spin{};
  if (!wheel_rates(k, p, rack, d_wc, d_spin)) return false;
  const double c = dot(up, spin_axis_of(k, p));
  rate = dot(up, d_wc) + k.geometry.wheel_radius * c * dot(up, d_spin) / std::sqrt(1.0 - c * c);
  return true;
}

Characteristics<double> ground_characteristics(const Linkage<double>& k, const Pose<double>& p,
                                               const Target<double>& t, const CornerGround& g) {
  const Vec3<double>& n = g.normal;
  const Vec3<double>& f = g.forward;
  Alignment<double> a = alignment(k, p);
  const Vec3<double> s = spin_axis_of(k, p);
  const Vec3<double> cp = contact_point_along(a.wheel_centre, s, k.geometry.wheel_radius, n);
  a.contact_point = cp;
  // Where the steering axis meets the ground plane through cp.
  const Vec3<double> kp = p.ubj - p.lbj;
  const double along = dot(n, cp - p.lbj) / dot(n, kp);
  const Vec3<double> ground_point = p.lbj + along * kp;
  // Outboard in the ground: n x f, in the corner's own coordinates (a
  // right corner's are mirrored, so this is outboard for it too).
  const Vec3<double> outboard = cross(n, f);
  a.scrub_mm = dot(cp - ground_point, outboard);
  a.trail_mm = dot(ground_point - cp, f);
  Characteristics<double> c = characteristics_at(k, p, t, a);
  // The wheel's outboard direction in the ground is (a_s, b_s) / q on the
  // ground's (outboard, forward) axes, its heading (-b_s, a_s) / q.
  const double a_s = dot(s, outboard);
  const double b_s = dot(s, f);
  const double q = std::sqrt(a_s * a_s + b_s * b_s);
  c.scrub_heading_mm = (c.scrub_mm * a_s - c.trail_mm * b_s) / q;
  c.trail_heading_mm = (c.scrub_mm * b_s + c.trail_mm * a_s) / q;
  return c;
}

}  // namespace kingpin::host
