// Builds the constraint model of a corner from its design geometry, after
// checking that the design can be solved at all. The checks are the core's
// own, so the host's file errors and the module's configuration errors can
// never disagree.
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/contact_point.hpp"
#include "kinematics/corner_geometry.hpp"
#include "kinematics/linear_solve.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"

namespace kingpin {

// The design contact point (from wheel centre, spin axis and radius) must lie
// this close to the origin, in mm: the frame's origin is the design
// contact-patch centre.
constexpr int kContactPointToleranceMm = 1;
// Unit vectors given by the caller must have |a|^2 within 1 +- 1/1000.
constexpr int kUnitTolerancePerMille = 1;

namespace detail {

template <typename T>
constexpr GeometryCheck<T> fault(GeometryFault f, PointId a, PointId b, const T& value) {
  return {f, a, b, value};
}

// Distance of p from the line through a and b (a != b), crossed with the
// unit axis: crossing the raw axis would square a product of two lengths,
// beyond Q39.24 for a large linkage.
template <typename T>
constexpr T distance_from_line(const Vec3<T>& p, const Vec3<T>& a, const Vec3<T>& b) {
  const Vec3<T> axis = b - a;
  const Vec3<T> unit = (Math<T>::from_int(1) / Math<T>::sqrt(norm2(axis))) * axis;
  return Math<T>::sqrt(norm2(cross(p - a, unit)));
}

template <typename T>
constexpr bool within_range(const T& c) {
  return Math<T>::abs(c) <= Math<T>::from_int(kMaxCoordinateMm);
}

// Every point inside the supported coordinate range (kMaxCoordinateMm),
// before anything is computed from them.
template <typename T>
constexpr GeometryCheck<T> check_range(const CornerGeometry<T>& g) {
  const int count = g.has_damper ? kPointCount : kHardpointCount;
  for (int i = 0; i < count; ++i) {
    const PointId id = static_cast<PointId>(i);  // kPoints[i].id
    const Vec3<T>& p = g.points.at(id);
    const T c[3] = {p.x, p.y, p.z};
    for (const T& v : c)
      if (!within_range(v)) return fault(GeometryFault::out_of_range, id, id, v);
  }
  return fault(GeometryFault::none, PointId::upper_front, PointId::upper_front,
               Math<T>::from_int(0));
}

template <typename T>
constexpr bool is_unit(const Vec3<T>& a) {
  const T tol = Math<T>::from_ratio(kUnitTolerancePerMille, 1000);
  return Math<T>::abs(norm2(a) - Math<T>::from_int(1)) <= tol;
}

template <typename T>
constexpr GeometryCheck<T> check_points(const CornerGeometry<T>& g) {
  const T zero = Math<T>::from_int(0);
  const T min_sep = Math<T>::min_separation();
  const Hardpoints<T>& h = g.points;
  for (int a = 0; a < kHardpointCount; ++a)
    for (int b = a + 1; b < kHardpointCount; ++b) {
      const PointId pa = static_cast<PointId>(a);  // kPoints[a].id
      const PointId pb = static_cast<PointId>(b);
      const T d = Math<T>::sqrt(norm2(h.at(pa) - h.at(pb)));
      if (!(d >= min_sep)) return fault(GeometryFault::coincident_points, pa, pb, d);
    }
  for (const Arm& arm : kArms) {
    const T d = distance_from_line(h.at(arm.joint), h.at(arm.front), h.at(arm.rear));
    if (!(d >= min_sep)) return fault(GeometryFault::ball_joint_on_axis, arm.joint, arm.front, d);
  }
  const Vec3<T>& ubj = h.at(PointId::upper_ball_joint);
  const Vec3<T>& lbj = h.at(PointId::lower_ball_joint);
  const T dt = distance_from_line(h.at(PointId::tie_rod_outer), lbj, ubj);
  if (!(dt >= min_sep))
    return fault(GeometryFault::upright_degenerate, PointId::tie_rod_outer,
                 PointId::upper_ball_joint, dt);
  if (!(ubj.y > lbj.y))
    return fault(GeometryFault::steering_axis_downward, PointId::upper_ball_joint,
                 PointId::lower_ball_joint, ubj.y - lbj.y);
  return fault(GeometryFault::none, PointId::upper_front, PointId::upper_front, zero);
}

template <typename T>
constexpr GeometryCheck<T> check_wheel(const CornerGeometry<T>& g) {
  const T zero = Math<T>::from_int(0);
  const PointId wc = PointId::wheel_centre;
  if (!(g.wheel_radius > zero))
    return fault(GeometryFault::bad_wheel_radius, wc, wc, g.wheel_radius);
  if (!is_unit(g.spin_axis)) return fault(GeometryFault::bad_spin_axis, wc, wc, norm2(g.spin_axis));
  if (!is_unit(g.rack_axis))
    return fault(GeometryFault::bad_rack_axis, PointId::tie_rod_inner, PointId::tie_rod_inner,
                 norm2(g.rack_axis));
  if (g.has_track && !(g.track > zero)) return fault(GeometryFault::bad_track, wc, wc, g.track);
  const Vec3<T> cp = contact_point(g.points.at(PointId::wheel_centre), g.spin_axis, g.wheel_radius);
  const T off = Math<T>::sqrt(norm2(cp));
  if (!(off <= Math<T>::from_int(kContactPointToleranceMm)))
    return fault(GeometryFault::contact_point_off_origin, wc, wc, off);
  return fault(GeometryFault::none, wc, wc, zero);
}

// The damper's arm point, in the basis of the wishbone that carries it.
template <typename T>
constexpr GeometryCheck<T> set_damper(const CornerGeometry<T>& g, BodyCoefficients<T>& out) {
  const T zero = Math<T>::from_int(0);
  const Hardpoints<T>& h = g.points;
  const Arm& arm = arm_of(g.damper_carrier);
  const Vec3<T>& front = h.at(arm.front);
  const Vec3<T>& rear = h.at(arm.rear);
  const Vec3<T>& joint = h.at(arm.joint);
  const Vec3<T>& arm_point = h.at(PointId::damper_arm_point);
  const T len = Math<T>::sqrt(norm2(arm_point - h.at(PointId::damper_chassis)));
  if (!(len >= Math<T>::min_separation()))
    return fault(GeometryFault::damper_degenerate, PointId::damper_chassis,
                 PointId::damper_arm_point, len);
  // On the pivot axis the arm point never moves: no motion ratio to speak of.
  const T off_axis = distance_from_line(arm_point, front, rear);
  if (!(off_axis >= Math<T>::min_separation()))
    return fault(GeometryFault::damper_degenerate, PointId::damper_arm_point, arm.front, off_axis);
  // Any point of the arm body is expressible; the basis only needs the arm
  // itself to be non-degenerate, which check_points() already proved.
  body_coefficients(rear - front, joint - front, arm_point - front, zero, out, BodyScale::length);
  return fault(GeometryFault::none, PointId::damper_arm_point, PointId::damper_arm_point, zero);
}

}  // namespace detail

// Fills `out` from `g` when the design can be solved; otherwise reports the
// first fault found and leaves `out` partly filled.
template <typename T>
constexpr GeometryCheck<T> make_linkage(const CornerGeometry<T>& g, Linkage<T>& out) {
  const T zero = Math<T>::from_int(0);
  const T one = Math<T>::from_int(1);
  GeometryCheck<T> check = detail::check_range(g);
  if (check.fault != GeometryFault::none) return check;
  check = detail::check_points(g);
  if (check.fault != GeometryFault::none) return check;
  check = detail::check_wheel(g);
  if (check.fault != GeometryFault::none) return check;

  out.geometry = g;
  const Pose<T> design = design_pose(out);
  const Target<T> still = {zero, zero};
  for (int i = 0; i < kDistanceResiduals; ++i) {
    out.length[i] = Math<T>::sqrt(norm2(detail::residual_vector(out, design, i, zero)));
    out.length_sq[i] = out.length[i] * out.length[i];
    out.inv_length[i] = one / out.length[i];
  }
  const Vec3<T> u = design.ubj - design.lbj;
  const Vec3<T> v = design.tro - design.lbj;
  body_coefficients(u, v, g.points.at(kHeight.point) - design.lbj, zero, out.wheel_centre,
                    BodyScale::length);
  body_coefficients(u, v, g.spin_axis, zero, out.spin_axis);
  out.damper_arm = {zero, zero, zero, zero, zero, zero};
  if (g.has_damper) {
    check = detail::set_damper(g, out.damper_arm);
    if (check.fault != GeometryFault::none) return check;
  }

  T jac[kUnknowns][kUnknowns] = {};
  T rhs[kUnknowns] = {};
  T sol[kUnknowns] = {};
  jacobian(out, design, still.rack, jac);
  if (!solve_linear(jac, rhs, sol))
    return detail::fault(GeometryFault::design_locked, PointId::upper_ball_joint,
                         PointId::lower_ball_joint, zero);
  return detail::fault(GeometryFault::none, PointId::upper_front, PointId::upper_front, zero);
}

}  // namespace kingpin
