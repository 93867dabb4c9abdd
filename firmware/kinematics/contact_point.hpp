// The tyre's contact point: from the wheel centre, one loaded radius along
// the unit vector in the wheel plane that points most steeply downward.
// That vector is -Y with its spin-axis component removed, normalised:
//   d = (-Y + s_y s) / sqrt(1 - s_y^2).
// On a ground of any unit normal n (the whole car in roll and pitch, whose
// ground is tilted against the body), the same with n for Y:
//   d = (-n + (n.s) s) / sqrt(1 - (n.s)^2),
// the wheel's lowest point along n; for n = Y it is the above to the bit.
#pragma once

#include "kinematics/number_traits.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

// `spin` is the unit spin axis; valid while the wheel is not lying flat.
template <typename T>
inline Vec3<T> contact_point(const Vec3<T>& wheel_centre, const Vec3<T>& spin, const T& radius) {
  const T one = Math<T>::from_int(1);
  const T sy = spin.y;
  const T scale = radius / Math<T>::sqrt(one - sy * sy);
  const Vec3<T> down = {sy * spin.x, sy * sy - one, sy * spin.z};
  return wheel_centre + scale * down;
}

// The wheel's lowest point along the unit `up` (the ground's normal).
template <typename T>
inline Vec3<T> contact_point_along(const Vec3<T>& wheel_centre, const Vec3<T>& spin,
                                   const T& radius, const Vec3<T>& up) {
  const T one = Math<T>::from_int(1);
  const T c = dot(up, spin);
  const T scale = radius / Math<T>::sqrt(one - c * c);
  const Vec3<T> down = {c * spin.x - up.x, c * spin.y - up.y, c * spin.z - up.z};
  return wheel_centre + scale * down;
}

}  // namespace kingpin
