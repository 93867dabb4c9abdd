// How the alignment changes along a pose rate (the joints' velocities per
// mm of travel or rack, pose_rates.hpp): the derivative of alignment()
// (characteristics.hpp) in closed form, term by term through the spin
// axis, the steering axis and the contact point. Exact: no finite
// difference, so no step to choose and no rounding divided by one (the
// tables' spline ends need the slopes to 1e-6 deg/mm; a central difference
// in fixed point, where an angle rounds to ~3e-6 deg, could not give them).
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

// 180 / pi as a ratio of ints (a continued-fraction convergent, relative
// error 2e-18): the derivative of an angle in radians, in degrees.
constexpr int kDegPerRadNumerator = 1204537366;
constexpr int kDegPerRadDenominator = 21023143;

// Per mm of whatever moved the pose at `rate`.
template <typename T>
struct AlignmentRate {
  T camber_deg;
  T toe_deg;
  T caster_deg;
  T kpi_deg;
  T scrub_mm;
  T trail_mm;
};

namespace detail {

// d atan2(y, x) in radians: (x dy - y dx) / (x^2 + y^2).
template <typename T>
constexpr T atan2_rate(const T& y, const T& x, const T& dy, const T& dx) {
  return (x * dy - y * dx) / (x * x + y * y);
}

}  // namespace detail

template <typename T>
inline AlignmentRate<T> alignment_rate(const Linkage<T>& k, const Pose<T>& p, const Pose<T>& rate) {
  const T zero = Math<T>::from_int(0);
  const T one = Math<T>::from_int(1);
  const T deg = Math<T>::from_ratio(kDegPerRadNumerator, kDegPerRadDenominator);
  const Vec3<T> u = p.ubj - p.lbj;  // the steering axis, upward
  const Vec3<T> v = p.tro - p.lbj;
  const Vec3<T> du = rate.ubj - rate.lbj;
  const Vec3<T> dv = rate.tro - rate.lbj;
  const Vec3<T> s = spin_axis_of(k, p);
  const Vec3<T> ds = body_point_change(k.spin_axis, u, v, du, dv);
  AlignmentRate<T> r = {};
  // camber = -asin(s_y), toe = atan2(s_z, s_x)
  const T cos_sq = one - s.y * s.y;
  const T inv_cos = one / Math<T>::sqrt(cos_sq);
  r.camber_deg = zero - ds.y * inv_cos * deg;
  r.toe_deg = detail::atan2_rate(s.z, s.x, ds.z, ds.x) * deg;
  // caster = atan2(-u_z, u_y), KPI = atan2(-u_x, u_y)
  r.caster_deg = detail::atan2_rate(zero - u.z, u.y, zero - du.z, du.y) * deg;
  r.kpi_deg = detail::atan2_rate(zero - u.x, u.y, zero - du.x, du.y) * deg;
  // The contact point cp = WC + (R / c) D, D = (s_y s_x, s_y^2 - 1, s_y s_z),
  // c = sqrt(1 - s_y^2): d(R / c) = (R / c) s_y ds_y / c^2.
  const T scale = k.geometry.wheel_radius * inv_cos;
  const Vec3<T> down = {s.y * s.x, s.y * s.y - one, s.y * s.z};
  const Vec3<T> d_down = {ds.y * s.x + s.y * ds.x, (s.y + s.y) * ds.y, ds.y * s.z + s.y * ds.z};
  const T d_scale_over_scale = s.y * ds.y / cos_sq;
  const Vec3<T> wc = wheel_centre_of(k, p);
  const Vec3<T> d_wc = rate.lbj + body_point_change(k.wheel_centre, u, v, du, dv);
  const Vec3<T> cp = wc + scale * down;
  const Vec3<T> d_cp = d_wc + scale * (d_down + d_scale_over_scale * down);
  // Where the steering axis meets the ground: LBJ + along u, along =
  // (cp_y - LBJ_y) / u_y; scrub = cp_x - (LBJ_x + along u_x), trail =
  // (LBJ_z + along u_z) - cp_z.
  const T along = (cp.y - p.lbj.y) / u.y;
  const T d_along = ((d_cp.y - rate.lbj.y) - along * du.y) / u.y;
  r.scrub_mm = d_cp.x - (rate.lbj.x + d_along * u.x + along * du.x);
  r.trail_mm = (rate.lbj.z + d_along * u.z + along * du.z) - d_cp.z;
  return r;
}

}  // namespace kingpin
