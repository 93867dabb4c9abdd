// The definitions of anti_geometry.hpp's templates, for a number type other
// than double (anti_geometry.cpp instantiates double).
#pragma once

#include "kinematics/number_traits.hpp"
#include "vehicle/anti_geometry.hpp"

namespace kingpin::host {

template <typename T>
std::optional<T> side_anti_pct(const CornerModelTpl<T>& m, const Characteristics<T>& c, Axle axle,
                               Mount at, const T& share, const VehicleDataTpl<T>& car,
                               const GroundFrameTpl<T>& ground) {
  if (!(share > T(0))) return std::nullopt;
  const Vec3<T> ref = m.to_body(at == Mount::outboard ? c.contact_point : c.wheel_centre);
  Vec3<T> d;  // in the body's side view (x, z)
  if (c.side_view_ic.present) {
    const Vec3<T> ic = m.to_body({c.contact_point.x, c.side_view_ic.b, c.side_view_ic.a});
    d = {ic.x - ref.x, T(0), ic.z - ref.z};
    if (!(Math<T>::sqrt(norm2(d)) > Math<T>::min_separation())) return std::nullopt;
  } else if (c.side_view_parallel.present) {
    const Vec3<T> b = m.to_body_direction({T(0), c.side_view_parallel.b, c.side_view_parallel.a});
    d = {b.x, T(0), b.z};
  } else {
    return std::nullopt;
  }
  const T along = dot(ground.forward, d);
  const T up = dot(ground.normal, d);
  if (!(Math<T>::abs(along) > Math<T>::parallel_sine() * Math<T>::sqrt(norm2(d))))
    return std::nullopt;
  const T tan_theta = (axle == Axle::front ? -up : up) / along;
  return T(100.0) * share * tan_theta * car.wheelbase / car.cg_height;
}

template <typename T>
std::optional<T> axle_anti_pct(const AxleModelTpl<T>& axle, const Characteristics<T>& left,
                               const Characteristics<T>& right, Axle which, Mount at,
                               const T& share, const VehicleDataTpl<T>& car,
                               const GroundFrameTpl<T>& ground) {
  const std::optional<T> l = side_anti_pct(axle.side[0], left, which, at, share, car, ground);
  const std::optional<T> r = side_anti_pct(axle.side[1], right, which, at, share, car, ground);
  if (!l || !r) return std::nullopt;
  return T(0.5) * (*l + *r);
}

}  // namespace kingpin::host
