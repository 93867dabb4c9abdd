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
struct RoadWheel {
  T forward;        // body x of the corner origin (its design contact patch), mm
  T lateral;        // |body y| of it, mm
  T ground_offset;  // its design height above the ground, mm (taken as on it)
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

// The wheels in the CAN order FL, FR, RL, RR; `axle_spacing` = x_f - x_r
// (mm, > 0).
template <typename T>
RoadPose<T> road_pose(const RoadWheel<T> (&w)[4], const T& axle_spacing) {
  const T one = Math<T>::from_int(1);
  const T two = Math<T>::from_int(2);
  RoadPose<T> out = {};
  const T rise = (w[0].travel + w[1].travel - w[2].travel - w[3].travel) / two;
  out.pitch_deg = Math<T>::atan2_deg(rise, axle_spacing);
  const T tan_pitch = rise / axle_spacing;
  const T cos_pitch = one / Math<T>::sqrt(one + tan_pitch * tan_pitch);
  const T sin_pitch = tan_pitch * cos_pitch;
  for (int a = 0; a < 2; ++a) {
    const RoadWheel<T>& l = w[2 * a];
    const RoadWheel<T>& r = w[2 * a + 1];
    const T vx = (l.contact.z + l.forward) - (r.contact.z + r.forward);
    const T vy = (l.contact.x + l.lateral) + (r.contact.x + r.lateral);
    const T vz = (l.contact.y - l.ground_offset) - (r.contact.y - r.ground_offset);
    const T rho = Math<T>::sqrt(vy * vy + vz * vz);
    const T ey = vy / rho, ez = vz / rho;
    const T x = tan_pitch * (vx / rho);
    const T y = Math<T>::sqrt(one - x * x);
    const T sin_roll = x * ey - y * ez;
    const T cos_roll = x * ez + y * ey;
    out.roll_deg[a] = Math<T>::atan2_deg(sin_roll, cos_roll);
    // The ground's normal in the corners' frames (X outboard, Y up, Z
    // forward): lateral part + for the left, - for the right.
    const T n_lateral = sin_roll * cos_pitch;
    const T n_up = cos_roll * cos_pitch;
    const T n_forward = Math<T>::from_int(0) - sin_pitch;
    for (int side = 0; side < 2; ++side) {
      const RoadWheel<T>& k = w[2 * a + side];
      T sc = one, cc = one, st = one, ct = one;
      Math<T>::sin_cos_deg(k.camber_deg, sc, cc);
      Math<T>::sin_cos_deg(k.toe_deg, st, ct);
      const T nx = side == 0 ? n_lateral : Math<T>::from_int(0) - n_lateral;
      const T u = cc * (nx * ct + n_forward * st) - n_up * sc;  // s . n
      out.road_camber_deg[2 * a + side] = Math<T>::from_int(0) - Math<T>::asin_deg(u);
    }
  }
  return out;
}

}  // namespace kingpin
