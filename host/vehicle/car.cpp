#include "vehicle/car.hpp"

#include "kinematics/contact_point.hpp"

namespace kingpin::host {

const char* corner_name(CornerId c) {
  static const char* const names[] = {"front left", "front right", "rear left", "rear right"};
  return names[static_cast<int>(c)];
}

const char* corner_prefix(CornerId c) {
  static const char* const names[] = {"fl", "fr", "rl", "rr"};
  return names[static_cast<int>(c)];
}

Vec3<double> CornerModel::to_body(const Vec3<double>& p) const {
  return {p.z + forward, side * (p.x + lateral), p.y};
}

Vec3<double> CornerModel::to_body_direction(const Vec3<double>& d) const {
  return {d.z, side * d.x, d.y};
}

Vec3<double> CornerModel::to_corner_direction(const Vec3<double>& b) const {
  return {side * b.y, b.z, b.x};
}

Vec3<double> Car::contact_patch(CornerId c) const {
  const CornerModel& m = corner(c);
  const CornerGeometry<double>& g = m.design.geometry;
  const Vec3<double> cp = contact_point(g.points.at(PointId::wheel_centre), g.spin_axis, g.wheel_radius);
  const Vec3<double> b = m.to_body(cp);
  return {b.x, b.y, 0.0};
}

}  // namespace kingpin::host
