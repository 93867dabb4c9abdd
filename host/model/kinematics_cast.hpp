// The core's records in another number type, each number converted by
// static_cast<U> and every flag carried as it is, as CornerDesignTpl::cast
// converts a design (model/corner_design.hpp): a corner's geometry, its
// built linkage (so a cast need not build it again), a pose and a target.
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/corner_geometry.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin::host::kinematics_cast {

template <typename U, typename T>
Vec3<U> vec(const Vec3<T>& v) {
  return {static_cast<U>(v.x), static_cast<U>(v.y), static_cast<U>(v.z)};
}

template <typename U, typename T>
CornerGeometry<U> geometry(const CornerGeometry<T>& g) {
  CornerGeometry<U> c{};
  for (int i = 0; i < kPointCount; ++i) c.points.point[i] = vec<U>(g.points.point[i]);
  c.spin_axis = vec<U>(g.spin_axis);
  c.wheel_radius = static_cast<U>(g.wheel_radius);
  c.static_toe_deg = static_cast<U>(g.static_toe_deg);
  c.rack_axis = vec<U>(g.rack_axis);
  c.has_track = g.has_track;
  c.track = static_cast<U>(g.track);
  c.has_damper = g.has_damper;
  c.damper_carrier = g.damper_carrier;
  return c;
}

template <typename U, typename T>
BodyCoefficients<U> body(const BodyCoefficients<T>& b) {
  return {static_cast<U>(b.scale_u), static_cast<U>(b.scale_v), static_cast<U>(b.scale_w),
          static_cast<U>(b.along_u), static_cast<U>(b.along_v), static_cast<U>(b.along_w)};
}

template <typename U, typename T>
Linkage<U> linkage(const Linkage<T>& k) {
  Linkage<U> c{};
  c.geometry = geometry<U>(k.geometry);
  for (int i = 0; i < kDistanceResiduals; ++i) {
    c.length[i] = static_cast<U>(k.length[i]);
    c.length_sq[i] = static_cast<U>(k.length_sq[i]);
    c.inv_length[i] = static_cast<U>(k.inv_length[i]);
  }
  c.wheel_centre = body<U>(k.wheel_centre);
  c.spin_axis = body<U>(k.spin_axis);
  c.damper_arm = body<U>(k.damper_arm);
  return c;
}

template <typename U, typename T>
Pose<U> pose(const Pose<T>& p) {
  return {vec<U>(p.ubj), vec<U>(p.lbj), vec<U>(p.tro)};
}

template <typename U, typename T>
Target<U> target(const Target<T>& t) {
  return {static_cast<U>(t.travel), static_cast<U>(t.rack)};
}

}  // namespace kingpin::host::kinematics_cast
