// How the wheel moves with travel at a fixed rack: its centre's, spin
// axis's and contact point's rates, carried by the pose's exact rate
// dx/dtravel (pose_rates.hpp: J x' = e8, no finite difference).
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"
#include "kinematics/pose_rates.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

// dWC/dtravel and ds/dtravel (wheel centre, spin axis) at pose p; false
// where the Jacobian is singular.
template <typename T>
constexpr bool wheel_rates(const Linkage<T>& k, const Pose<T>& p, const T& rack, Vec3<T>& d_wc,
                           Vec3<T>& d_spin) {
  Pose<T> x = {};
  if (!pose_rates(k, p, rack, x)) return false;
  const Vec3<T>& d_ubj = x.ubj;
  const Vec3<T>& d_lbj = x.lbj;
  const Vec3<T>& d_tro = x.tro;
  const Vec3<T> u = p.ubj - p.lbj;
  const Vec3<T> v = p.tro - p.lbj;
  const Vec3<T> du = d_ubj - d_lbj;
  const Vec3<T> dv = d_tro - d_lbj;
  d_wc = d_lbj + body_point_change(k.wheel_centre, u, v, du, dv);
  d_spin = body_point_change(k.spin_axis, u, v, du, dv);
  return true;
}

// dCP/dtravel at pose p. CP = WC + R d(s) with, as contact_point.hpp writes
// it, d = (s_y s_x, s_y^2 - 1, s_y s_z) / q with
// q = sqrt(1 - s_y^2), whose derivative is
//   dd = (ds_y s_x + s_y ds_x, 2 s_y ds_y, ds_y s_z + s_y ds_z) / q
//        + (s_y ds_y / q^3) (s_y s_x, s_y^2 - 1, s_y s_z).
template <typename T>
inline bool contact_point_rate(const Linkage<T>& k, const Pose<T>& p, const T& rack,
                               Vec3<T>& rate) {
  Vec3<T> d_wc = {};
  Vec3<T> ds = {};
  if (!wheel_rates(k, p, rack, d_wc, ds)) return false;
  const Vec3<T> s = spin_axis_of(k, p);
  const T one = Math<T>::from_int(1);
  const T two = Math<T>::from_int(2);
  const T q = Math<T>::sqrt(one - s.y * s.y);
  const Vec3<T> down = {s.y * s.x, s.y * s.y - one, s.y * s.z};
  const Vec3<T> turn = {ds.y * s.x + s.y * ds.x, two * s.y * ds.y, ds.y * s.z + s.y * ds.z};
  const Vec3<T> d_down = (one / q) * turn + (s.y * ds.y / (q * q * q)) * down;
  rate = d_wc + k.geometry.wheel_radius * d_down;
  return true;
}

}  // namespace kingpin
