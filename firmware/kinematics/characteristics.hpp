// Suspension characteristics of a solved pose. Definitions (and how they
// differ from other tools) are in docs/conventions.md; angles in degrees,
// lengths in millimetres, the seed paper's frame (X outboard, Y up, Z fwd).
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/contact_point.hpp"
#include "kinematics/linear_solve.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"
#include "kinematics/pose_rates.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

// The seed paper's orientation angles of one wishbone.
template <typename T>
struct ArmAngles {
  T swing_deg;  // Ux/Lx: front-view angle of pivot axis -> ball joint, from +X, up +
  T pitch_deg;  // Uy/Ly: pivot axis (rear -> front) projected on YZ, from +Z, up +
  T yaw_deg;    // Uz/Lz: pivot axis to its YZ projection, front outboard +
};

// A point that may not exist (an instant centre of parallel lines).
template <typename T>
struct Optional2 {
  bool present;
  T a;
  T b;
};

// The wheel's alignment and steering-axis geometry at a solved pose: what
// the real-time tables hold, and the first part of Characteristics.
template <typename T>
struct Alignment {
  T camber_deg;
  T toe_deg;
  T caster_deg;
  T kpi_deg;
  T steer_deg;
  T scrub_mm;
  T trail_mm;
  Vec3<T> wheel_centre;
  Vec3<T> contact_point;
};

// Everything the simulator reports of a solved pose: the alignment (what
// the real-time tables hold) and the rest.
template <typename T>
struct Characteristics : Alignment<T> {
  Vec3<T> ubj;
  Vec3<T> lbj;
  Vec3<T> tro;
  Optional2<T> front_view_ic;  // (x, y) in the plane z = CP_z
  // (y, unused): height above the current ground y = CP_y at the body's
  // centre plane x = -track/2, on the line from CP toward the front-view IC
  // (parallel to the arms when they are parallel)
  Optional2<T> roll_centre;
  Optional2<T> side_view_ic;  // (z, y) in the plane x = CP_x
  // The arms' common direction, (x, y) in front view and (z, y) in side
  // view, where their lines are parallel (and so have no IC).
  Optional2<T> front_view_parallel;
  Optional2<T> side_view_parallel;
  ArmAngles<T> upper;
  ArmAngles<T> lower;
  Optional2<T> motion_ratio;  // (d damper length / d travel, unused)
  T residual_mm;              // worst constraint error of the pose
  // Scrub and trail along the steered wheel's own axes in the ground plane
  // (its heading s x Y and the outboard normal to it) rather than the
  // body's X and Z.
  T scrub_heading_mm;
  T trail_heading_mm;
};

// The damper's moving end at pose p: rigid with the wishbone that carries it.
template <typename T>
constexpr Vec3<T> damper_arm_point(const Linkage<T>& k, const Pose<T>& p) {
  const Hardpoints<T>& h = k.geometry.points;
  const Arm& arm = arm_of(k.geometry.damper_carrier);
  const Vec3<T>& front = h.at(arm.front);
  const Vec3<T>& rear = h.at(arm.rear);
  return front + body_point(k.damper_arm, rear - front,
                            detail::block(p, detail::block_of(arm.joint)) - front);
}

// The damper's length at pose p (chassis mount to arm point), mm.
template <typename T>
inline T damper_length(const Linkage<T>& k, const Pose<T>& p) {
  return Math<T>::sqrt(
      norm2(damper_arm_point(k, p) - k.geometry.points.at(PointId::damper_chassis)));
}

// The damper length's change along a pose rate (pose_rates.hpp): the arm
// point moves rigidly with its wishbone, whose pivots are fixed.
template <typename T>
inline T damper_rate(const Linkage<T>& k, const Pose<T>& p, const Pose<T>& rate) {
  const T zero = Math<T>::from_int(0);
  const Hardpoints<T>& h = k.geometry.points;
  const Arm& arm = arm_of(k.geometry.damper_carrier);
  const Vec3<T>& front = h.at(arm.front);
  const Vec3<T>& rear = h.at(arm.rear);
  const int joint_block = detail::block_of(arm.joint);
  const Vec3<T>& joint = detail::block(p, joint_block);
  const Vec3<T> d_joint = detail::block(rate, joint_block);
  // Only v = joint - front moves.
  const Vec3<T> d_arm =
      body_point_change(k.damper_arm, rear - front, joint - front, {zero, zero, zero}, d_joint);
  const Vec3<T> along = damper_arm_point(k, p) - h.at(PointId::damper_chassis);
  return dot(along, d_arm) / Math<T>::sqrt(norm2(along));
}

namespace detail {

template <typename T>
inline ArmAngles<T> arm_angles(const Vec3<T>& front, const Vec3<T>& rear, const Vec3<T>& joint) {
  const Vec3<T> axis = front - rear;
  const Vec3<T> foot = rear + (dot(joint - rear, axis) / norm2(axis)) * axis;
  const Vec3<T> arm = joint - foot;
  const T yz = Math<T>::sqrt(axis.y * axis.y + axis.z * axis.z);
  return {Math<T>::atan2_deg(arm.y, arm.x), Math<T>::atan2_deg(axis.y, axis.z),
          Math<T>::atan2_deg(axis.x, yz)};
}

// Line where the plane through p0, p1, p2 meets the plane {coordinate `cut`
// of a point = value}, as n_a * a + n_b * b = e over the two other
// coordinates (a, b): (x, y) for a cut in z, (z, y) for a cut in x.
template <typename T>
struct PlaneLine {
  T na;
  T nb;
  T e;
};

enum class Cut : unsigned char { z, x };

// The plane's normal is made a unit vector, from the cross product of unit
// edge vectors: the line's coefficients are then unitless and its offset a
// length, so intersect() forms nothing beyond the square of a length (the
// raw normal, a product of two lengths, took fixed point past its range).
template <typename T>
inline Vec3<T> unit_normal(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2) {
  const T one = Math<T>::from_int(1);
  const Vec3<T> a = p1 - p0;
  const Vec3<T> b = p2 - p0;
  const Vec3<T> n = cross((one / Math<T>::sqrt(norm2(a))) * a, (one / Math<T>::sqrt(norm2(b))) * b);
  return (one / Math<T>::sqrt(norm2(n))) * n;
}

template <typename T>
inline PlaneLine<T> plane_cut(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2, Cut cut,
                              const T& value) {
  const Vec3<T> n = unit_normal(p0, p1, p2);
  const T d = dot(n, p0);
  if (cut == Cut::z) return {n.x, n.y, d - n.z * value};
  return {n.z, n.y, d - n.x * value};
}

template <typename T>
inline Optional2<T> intersect(const PlaneLine<T>& l1, const PlaneLine<T>& l2) {
  const T zero = Math<T>::from_int(0);
  const T det = l1.na * l2.nb - l2.na * l1.nb;
  const T scale = Math<T>::sqrt((l1.na * l1.na + l1.nb * l1.nb) * (l2.na * l2.na + l2.nb * l2.nb));
  if (!(Math<T>::abs(det) > Math<T>::parallel_sine() * scale)) return {false, zero, zero};
  return {true, (l1.e * l2.nb - l2.e * l1.nb) / det, (l1.na * l2.e - l2.na * l1.e) / det};
}

// The direction (a, b) of a plane-cut line, or absent when the cut is
// degenerate (the plane parallel to the cutting plane).
template <typename T>
constexpr Optional2<T> line_direction(const PlaneLine<T>& l) {
  const T zero = Math<T>::from_int(0);
  if (l.na == zero && l.nb == zero) return {false, zero, zero};
  return {true, l.nb, zero - l.na};
}

// The rise over a horizontal run `run` of a line of direction (dx, dy);
// absent when the line is vertical.
template <typename T>
inline Optional2<T> height_along(const T& dx, const T& dy, const T& run) {
  const T zero = Math<T>::from_int(0);
  if (!(Math<T>::abs(dx) > Math<T>::parallel_sine() * Math<T>::sqrt(dx * dx + dy * dy)))
    return {false, zero, zero};
  return {true, dy * run / dx, zero};
}

template <typename T>
inline T distance_error(const Vec3<T>& d, const T& length) {
  return Math<T>::abs(Math<T>::sqrt(norm2(d)) - length);
}

// d(damper length)/d(travel) from the pose's rate dx/dtravel = J^-1 e8.
template <typename T>
inline Optional2<T> motion_ratio(const Linkage<T>& k, const Pose<T>& p, const T& rack) {
  const T zero = Math<T>::from_int(0);
  Pose<T> rate = {};
  if (!pose_rates(k, p, rack, rate)) return {false, zero, zero};
  return {true, damper_rate(k, p, rate), zero};
}

}  // namespace detail

template <typename T>
inline Alignment<T> alignment(const Linkage<T>& k, const Pose<T>& p) {
  const T zero = Math<T>::from_int(0);
  const CornerGeometry<T>& g = k.geometry;
  Alignment<T> a = {};
  a.wheel_centre = wheel_centre_of(k, p);
  const Vec3<T> s = spin_axis_of(k, p);
  const Vec3<T> kp = p.ubj - p.lbj;  // steering axis, upward
  a.camber_deg = zero - Math<T>::asin_deg(s.y);
  a.toe_deg = Math<T>::atan2_deg(s.z, s.x);
  a.caster_deg = Math<T>::atan2_deg(zero - kp.z, kp.y);
  a.kpi_deg = Math<T>::atan2_deg(zero - kp.x, kp.y);
  a.steer_deg = g.static_toe_deg - a.toe_deg;
  const Vec3<T> cp = contact_point(a.wheel_centre, s, g.wheel_radius);
  a.contact_point = cp;
  const T along = (cp.y - p.lbj.y) / kp.y;  // steering axis meets the ground
  a.scrub_mm = cp.x - (p.lbj.x + along * kp.x);
  a.trail_mm = (p.lbj.z + along * kp.z) - cp.z;
  return a;
}

// The rest of a pose's characteristics around its alignment `a`: the
// instant centres cut at a's contact point, the heading scrub and trail
// from a's (on the ground y = CP_y). characteristics() gives the corner's
// own; the whole car passes an alignment on its tilted ground
// (vehicle/ground_alignment.hpp).
template <typename T>
inline Characteristics<T> characteristics_at(const Linkage<T>& k, const Pose<T>& p,
                                             const Target<T>& t, const Alignment<T>& a) {
  const T zero = Math<T>::from_int(0);
  const CornerGeometry<T>& g = k.geometry;
  const Hardpoints<T>& h = g.points;
  Characteristics<T> c = {};
  static_cast<Alignment<T>&>(c) = a;
  c.ubj = p.ubj;
  c.lbj = p.lbj;
  c.tro = p.tro;
  const Vec3<T> cp = c.contact_point;

  using detail::Cut;
  const detail::PlaneLine<T> upper_front_view =
      detail::plane_cut(h.at(PointId::upper_front), h.at(PointId::upper_rear), p.ubj, Cut::z, cp.z);
  c.front_view_ic = detail::intersect(
      upper_front_view, detail::plane_cut(h.at(PointId::lower_front), h.at(PointId::lower_rear),
                                          p.lbj, Cut::z, cp.z));
  c.front_view_parallel = {false, zero, zero};
  if (!c.front_view_ic.present) c.front_view_parallel = detail::line_direction(upper_front_view);
  // The roll centre of a symmetric axle: where the line CP -> IC meets the
  // body's centre plane, half the design track inboard of the design CP.
  c.roll_centre = {false, zero, zero};
  if (g.has_track) {
    const T to_centre = zero - g.track / Math<T>::from_int(2) - cp.x;
    if (c.front_view_ic.present) {
      const T run = c.front_view_ic.a - cp.x;
      if (Math<T>::abs(run) > Math<T>::min_separation())
        c.roll_centre = {true, (c.front_view_ic.b - cp.y) * to_centre / run, zero};
    } else if (c.front_view_parallel.present) {
      c.roll_centre =
          detail::height_along(c.front_view_parallel.a, c.front_view_parallel.b, to_centre);
    }
  }
  const detail::PlaneLine<T> upper_side_view =
      detail::plane_cut(h.at(PointId::upper_front), h.at(PointId::upper_rear), p.ubj, Cut::x, cp.x);
  c.side_view_ic = detail::intersect(
      upper_side_view, detail::plane_cut(h.at(PointId::lower_front), h.at(PointId::lower_rear),
                                         p.lbj, Cut::x, cp.x));
  c.side_view_parallel = {false, zero, zero};
  if (!c.side_view_ic.present) c.side_view_parallel = detail::line_direction(upper_side_view);

  // Scrub and trail along the wheel's heading: the offset G - CP in the
  // ground is (-scrub, 0, trail); the wheel's outboard normal in the ground
  // is (s_x, 0, s_z) / q and its heading (-s_z, 0, s_x) / q.
  const Vec3<T> s = spin_axis_of(k, p);
  const T q = Math<T>::sqrt(s.x * s.x + s.z * s.z);
  c.scrub_heading_mm = (c.scrub_mm * s.x - c.trail_mm * s.z) / q;
  c.trail_heading_mm = (c.scrub_mm * s.z + c.trail_mm * s.x) / q;

  c.upper = detail::arm_angles(h.at(PointId::upper_front), h.at(PointId::upper_rear), p.ubj);
  c.lower = detail::arm_angles(h.at(PointId::lower_front), h.at(PointId::lower_rear), p.lbj);
  c.motion_ratio = {false, zero, zero};
  if (g.has_damper) c.motion_ratio = detail::motion_ratio(k, p, t.rack);

  T worst = Math<T>::abs(c.wheel_centre.y - (h.at(kHeight.point).y + t.travel));
  for (int i = 0; i < kDistanceResiduals; ++i) {
    const T e = detail::distance_error(detail::residual_vector(k, p, i, t.rack), k.length[i]);
    if (e > worst) worst = e;
  }
  c.residual_mm = worst;
  return c;
}

template <typename T>
inline Characteristics<T> characteristics(const Linkage<T>& k, const Pose<T>& p,
                                          const Target<T>& t) {
  return characteristics_at(k, p, t, alignment(k, p));
}

}  // namespace kingpin
