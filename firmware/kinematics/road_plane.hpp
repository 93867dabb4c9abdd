// The ground under a car from its four wheels' poses, and each wheel's
// camber relative to it: what the module reports as camber to the road
// (module/module.hpp), generic over the number type like the rest of the
// kinematics (double on the host, Fixed in the core).
//
// The definitions are `kingpin vehicle`'s (docs/conventions.md, "Vehicle
// motions"), solved the other way round: from the four wheels' travels and
// contact points to the pose.
//  - Pitch θ (nose down +): the two axles' mean travels m_f, m_r differ by
//    (x_f - x_r) tan θ, x_a the axle's longitudinal position.
//  - The ground under an axle: the plane through its two contact patches
//    G_L, G_R (body frame, ISO 8855) whose normal has that pitch,
//    n = (-sin θ, sin φ cos θ, cos φ cos θ); n · (G_L - G_R) = 0 gives the
//    axle's roll φ (right side down +) exactly, no small angles. With
//    v = G_L - G_R, ρ = |(v_y, v_z)| and x = tan θ v_x / ρ:
//      (sin φ, cos φ) = x (v_y, v_z) / ρ + sqrt(1 - x²) (-v_z, v_y) / ρ.
//    The two axles' rolls differ only when the car is warped (a twisted
//    road, a kerb): each wheel is then referred to its own axle's ground.
//  - Camber to the road: -asin(s · n), s the wheel's unit spin axis, n in
//    its corner frame: (±n_y, n_z, n_x) (+ left, - right: a right corner is
//    the mirror image), s = (cos c cos t, -sin c, cos c sin t) from its
//    camber c and toe t.
#pragma once

#include "kinematics/number_traits.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

// One wheel as the plane needs it: where its corner frame sits on the body
// and its state.
template <typename T>
struct RoadPlacement {
  T forward;  // body x (ISO 8855, forward) of the corner's origin, its design contact patch, mm
  T lateral;  // |body y| of it (> 0), mm
  T ground_offset;  // its design height above the ground (within 1 mm, taken as on it), mm
};

template <typename T>
struct RoadWheel {
  RoadPlacement<T> place;
  Vec3<T> contact;  // the contact point in the corner frame, mm
  T travel;         // the corner's wheel travel, mm
  T camber_deg;
  T toe_deg;
};

template <typename T>
struct RoadPose {
  T pitch_deg;
  T roll_deg[2];         // front, rear axle
  T road_camber_deg[4];  // FL, FR, RL, RR
};

namespace detail {

// a * b, a + b, a - b out of line: the core's Fixed arithmetic (a
// saturating 64-bit sum is ~40 bytes on a Cortex-M3) is inlined wherever it
// is written, and this function writes many of them (flash).
template <typename T>
[[gnu::noinline]] T times(const T& a, const T& b) {
  return a * b;
}
template <typename T>
[[gnu::noinline]] T plus(const T& a, const T& b) {
  return a + b;
}
template <typename T>
[[gnu::noinline]] T minus(const T& a, const T& b) {
  return a - b;
}
// Where the wheel's contact patch is on the body (ISO 8855): its corner
// frame's origin plus the contact point, x forward, y outboard, z above
// the ground.
template <typename T>
[[gnu::noinline]] Vec3<T> patch_on_body(const RoadWheel<T>& w) {
  return {plus(w.contact.z, w.place.forward), plus(w.contact.x, w.place.lateral),
          minus(w.contact.y, w.place.ground_offset)};
}

}  // namespace detail

// The wheels in the CAN order FL, FR, RL, RR; `axle_spacing` = x_f - x_r
// (mm, > 0).
template <typename T>
RoadPose<T> road_pose(const RoadWheel<T> (&w)[4], const T& axle_spacing) {
  using detail::minus;
  using detail::plus;
  using detail::times;
  const T one = Math<T>::from_int(1);
  RoadPose<T> out = {};
  // Twice the mean travels' difference over twice the spacing.
  const T rise = minus(plus(w[0].travel, w[1].travel), plus(w[2].travel, w[3].travel));
  const T run = plus(axle_spacing, axle_spacing);
  out.pitch_deg = Math<T>::atan2_deg(rise, run);
  const T tan_pitch = rise / run;
  const T cos_pitch = one / Math<T>::sqrt(plus(one, times(tan_pitch, tan_pitch)));
  const T n_forward = -times(tan_pitch, cos_pitch);  // -sin(pitch)
  for (int a = 0; a < 2; ++a) {
    // v = G_L - G_R; a right patch's y is minus its outboard distance.
    const Vec3<T> l = detail::patch_on_body(w[2 * a]);
    const Vec3<T> r = detail::patch_on_body(w[2 * a + 1]);
    const T vx = minus(l.x, r.x), vy = plus(l.y, r.y), vz = minus(l.z, r.z);
    const T rho = Math<T>::sqrt(plus(times(vy, vy), times(vz, vz)));
    const T ey = vy / rho, ez = vz / rho;
    const T x = times(tan_pitch, vx / rho);
    const T y = Math<T>::sqrt(minus(one, times(x, x)));
    const T sin_roll = minus(times(x, ey), times(y, ez));
    const T cos_roll = plus(times(x, ez), times(y, ey));
    out.roll_deg[a] = Math<T>::atan2_deg(sin_roll, cos_roll);
    // The ground's normal in the corners' frames (X outboard, Y up, Z
    // forward): its lateral part + for the left, - for the right.
    const T n_lateral = times(sin_roll, cos_pitch);
    const T n_up = times(cos_roll, cos_pitch);
    for (int side = 0; side < 2; ++side) {
      const RoadWheel<T>& k = w[2 * a + side];
      T sc = one, cc = one, st = one, ct = one;
      Math<T>::sin_cos_deg(k.camber_deg, sc, cc);
      Math<T>::sin_cos_deg(k.toe_deg, st, ct);
      const T nx = side == 0 ? n_lateral : -n_lateral;
      const T u =
          minus(times(cc, plus(times(nx, ct), times(n_forward, st))), times(n_up, sc));  // s . n
      out.road_camber_deg[2 * a + side] = -Math<T>::asin_deg(u);
    }
  }
  return out;
}

}  // namespace kingpin
