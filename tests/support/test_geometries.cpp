#include "support/test_geometries.hpp"

#include <cmath>

namespace geometries {
namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

kingpin::CornerGeometry<double> blank() {
  kingpin::CornerGeometry<double> g{};
  g.rack_axis = {1.0, 0.0, 0.0};
  g.has_track = false;
  g.has_damper = false;
  return g;
}

}  // namespace

kingpin::Vec3<double> spin_axis(double camber_deg, double toe_deg) {
  const double c = camber_deg * kRad;
  const double t = toe_deg * kRad;
  return {std::cos(c) * std::cos(t), -std::sin(c), std::cos(c) * std::sin(t)};
}

kingpin::Vec3<double> wheel_centre_over_origin(const kingpin::Vec3<double>& s, double radius) {
  // d = (-Y + s_y s) / |...|, and |-Y + s_y s| = sqrt(1 - s_y^2).
  const double n = std::sqrt(1.0 - s.y * s.y);
  return {-radius * s.y * s.x / n, -radius * (s.y * s.y - 1.0) / n, -radius * s.y * s.z / n};
}

kingpin::CornerGeometry<double> fs_front() {
  kingpin::CornerGeometry<double> g = blank();
  kingpin::Hardpoints<double>& h = g.points;
  h.at(kingpin::PointId::upper_front) = {-330, 290, 100};
  h.at(kingpin::PointId::upper_rear) = {-330, 280, -120};
  h.at(kingpin::PointId::upper_ball_joint) = {-35, 320, -10};
  h.at(kingpin::PointId::lower_front) = {-360, 120, 120};
  h.at(kingpin::PointId::lower_rear) = {-360, 125, -130};
  h.at(kingpin::PointId::lower_ball_joint) = {-20, 115, 5};
  h.at(kingpin::PointId::tie_rod_inner) = {-340, 150, 70};
  h.at(kingpin::PointId::tie_rod_outer) = {-45, 160, 70};
  h.at(kingpin::PointId::wheel_centre) = {-228.0 * std::tan(1.0 * kRad), 228, 0};
  g.spin_axis = spin_axis(-1.0, 0.0);
  g.wheel_radius = 228.0 / std::cos(1.0 * kRad);
  g.static_toe_deg = 0.0;
  g.has_track = true;
  g.track = 1200.0;
  g.has_damper = true;
  g.points.at(kingpin::PointId::damper_chassis) = {-250, 480, -10};
  g.points.at(kingpin::PointId::damper_arm_point) = {-60, 125, -5};
  g.damper_carrier = kingpin::Body::lower_arm;
  return g;
}

kingpin::CornerGeometry<double> rear_like() {
  kingpin::CornerGeometry<double> g = blank();
  kingpin::Hardpoints<double>& h = g.points;
  h.at(kingpin::PointId::upper_front) = {-300, 300, 120};
  h.at(kingpin::PointId::upper_rear) = {-310, 290, -150};
  h.at(kingpin::PointId::upper_ball_joint) = {-40, 330, 10};
  h.at(kingpin::PointId::lower_front) = {-330, 110, 150};
  h.at(kingpin::PointId::lower_rear) = {-340, 120, -140};
  h.at(kingpin::PointId::lower_ball_joint) = {-25, 110, -5};
  h.at(kingpin::PointId::tie_rod_inner) = {-320, 140, -110};
  h.at(kingpin::PointId::tie_rod_outer) = {-50, 135, -100};
  g.spin_axis = spin_axis(-1.5, 0.3);
  g.wheel_radius = 230.0;
  h.at(kingpin::PointId::wheel_centre) = wheel_centre_over_origin(g.spin_axis, g.wheel_radius);
  g.static_toe_deg = 0.3;
  const double n = std::sqrt(1.0 + 0.05 * 0.05 + 0.02 * 0.02);
  g.rack_axis = {1.0 / n, 0.05 / n, 0.02 / n};
  g.has_track = true;
  g.track = 1180.0;
  g.has_damper = true;
  g.points.at(kingpin::PointId::damper_chassis) = {-200, 520, 20};
  g.points.at(kingpin::PointId::damper_arm_point) = {-110, 322, 5};
  g.damper_carrier = kingpin::Body::upper_arm;
  return g;
}

kingpin::CornerGeometry<double> parallelogram() {
  kingpin::CornerGeometry<double> g = blank();
  kingpin::Hardpoints<double>& h = g.points;
  // Both arms 280 long, horizontal, pivots at x = -300; upright vertical.
  h.at(kingpin::PointId::upper_front) = {-300, 300, 100};
  h.at(kingpin::PointId::upper_rear) = {-300, 300, -100};
  h.at(kingpin::PointId::upper_ball_joint) = {-20, 300, 0};
  h.at(kingpin::PointId::lower_front) = {-300, 100, 100};
  h.at(kingpin::PointId::lower_rear) = {-300, 100, -100};
  h.at(kingpin::PointId::lower_ball_joint) = {-20, 100, 0};
  // Tie rod = the lower arm's radius vector shifted to the steering arm.
  h.at(kingpin::PointId::tie_rod_outer) = {-40, 150, 80};
  h.at(kingpin::PointId::tie_rod_inner) = {-320, 150, 80};
  g.spin_axis = {1, 0, 0};
  g.wheel_radius = 228.0;
  h.at(kingpin::PointId::wheel_centre) = {0, 228, 0};
  g.static_toe_deg = 0.0;
  g.has_track = true;
  g.track = 1200.0;
  return g;
}

kingpin::CornerGeometry<double> locked() {
  kingpin::CornerGeometry<double> g = parallelogram();
  kingpin::Hardpoints<double>& h = g.points;
  // Arms 100 long hanging straight down from pivot axes along Z.
  h.at(kingpin::PointId::upper_front) = {-200, 400, 100};
  h.at(kingpin::PointId::upper_rear) = {-200, 400, -100};
  h.at(kingpin::PointId::upper_ball_joint) = {-200, 300, 0};
  h.at(kingpin::PointId::lower_front) = {-200, 200, 100};
  h.at(kingpin::PointId::lower_rear) = {-200, 200, -100};
  h.at(kingpin::PointId::lower_ball_joint) = {-200, 100, 0};
  h.at(kingpin::PointId::tie_rod_outer) = {-230, 150, 80};
  h.at(kingpin::PointId::tie_rod_inner) = {-230, 250, 80};
  return g;
}

Solved solve_from_design(const kingpin::Linkage<double>& k, double travel, double rack) {
  Solved s{};
  s.pose = kingpin::design_pose(k);
  const kingpin::Target<double> to = {travel, rack};
  s.report = kingpin::march(k, s.pose, kingpin::Target<double>{0.0, 0.0}, to);
  s.c = kingpin::characteristics(k, s.pose, to);
  return s;
}

double distance(const kingpin::Vec3<double>& a, const kingpin::Vec3<double>& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  const double dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace geometries
