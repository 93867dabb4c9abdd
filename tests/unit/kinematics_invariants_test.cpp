// Rigid-body invariants of every solved pose: link lengths, the upright's
// shape, a unit spin axis, and each ball joint on its arm's circle.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using geometries::distance;
using kingpin::CornerGeometry;
using kingpin::Vec3;

namespace {

constexpr double kLengthTol = 1e-9;  // mm

Vec3<double> minus(const Vec3<double>& a, const Vec3<double>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
double dot3(const Vec3<double>& a, const Vec3<double>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Angle between a and b, degrees.
double angle_deg(const Vec3<double>& a, const Vec3<double>& b) {
  const double c = dot3(a, b) / std::sqrt(dot3(a, a) * dot3(b, b));
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

// (travel, rack) points spread over the working range.
constexpr double kTargets[][2] = {{-60, -20}, {-35, 10}, {-10, 0},  {0, 20},
                                  {15, -20},  {30, 5},   {45, -10}, {60, 20}};

void check_rigid(const CornerGeometry<double>& g) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const kingpin::Hardpoints<double>& h = g.points;
  const Vec3<double> upright[4] = {
      h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::lower_ball_joint),
      h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::wheel_centre)};
  const double s_k = angle_deg(g.spin_axis, minus(h.at(kingpin::PointId::upper_ball_joint),
                                                  h.at(kingpin::PointId::lower_ball_joint)));
  for (const auto& t : kTargets) {
    const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    const Vec3<double> now[4] = {s.c.ubj, s.c.lbj, s.c.tro, s.c.wheel_centre};
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        DOUBLES_EQUAL(distance(upright[a], upright[b]), distance(now[a], now[b]), kLengthTol);
    // Links to the chassis.
    const Vec3<double> tri = {h.at(kingpin::PointId::tie_rod_inner).x + t[1] * g.rack_axis.x,
                              h.at(kingpin::PointId::tie_rod_inner).y + t[1] * g.rack_axis.y,
                              h.at(kingpin::PointId::tie_rod_inner).z + t[1] * g.rack_axis.z};
    DOUBLES_EQUAL(
        distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_front)),
        distance(s.c.ubj, h.at(kingpin::PointId::upper_front)), kLengthTol);
    DOUBLES_EQUAL(
        distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_rear)),
        distance(s.c.ubj, h.at(kingpin::PointId::upper_rear)), kLengthTol);
    DOUBLES_EQUAL(
        distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_front)),
        distance(s.c.lbj, h.at(kingpin::PointId::lower_front)), kLengthTol);
    DOUBLES_EQUAL(
        distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_rear)),
        distance(s.c.lbj, h.at(kingpin::PointId::lower_rear)), kLengthTol);
    DOUBLES_EQUAL(
        distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::tie_rod_inner)),
        distance(s.c.tro, tri), kLengthTol);
    DOUBLES_EQUAL(h.at(kingpin::PointId::wheel_centre).y + t[0], s.c.wheel_centre.y, kLengthTol);
    // The spin axis stays a unit vector at a fixed angle to the kingpin.
    const Vec3<double> spin = kingpin::spin_axis_of(k, s.pose);
    DOUBLES_EQUAL(1.0, std::sqrt(dot3(spin, spin)), 1e-12);
    DOUBLES_EQUAL(s_k, angle_deg(spin, minus(s.c.ubj, s.c.lbj)), 1e-9);
  }
}

// A ball joint on its arm's circle: fixed distance to both pivots and a
// fixed projection onto the pivot axis.
void check_circle(const Vec3<double>& front, const Vec3<double>& rear, const Vec3<double>& design,
                  const Vec3<double>& now) {
  const Vec3<double> axis = minus(rear, front);
  const double n = std::sqrt(dot3(axis, axis));
  DOUBLES_EQUAL(distance(design, front), distance(now, front), kLengthTol);
  DOUBLES_EQUAL(distance(design, rear), distance(now, rear), kLengthTol);
  DOUBLES_EQUAL(dot3(minus(design, front), axis) / n, dot3(minus(now, front), axis) / n,
                kLengthTol);
}

}  // namespace

TEST_GROUP(KinematicsInvariants){};

TEST(KinematicsInvariants, FsFrontIsRigid) { check_rigid(geometries::fs_front()); }

TEST(KinematicsInvariants, RearLikeIsRigid) { check_rigid(geometries::rear_like()); }

TEST(KinematicsInvariants, BallJointsStayOnTheirCircles) {
  const CornerGeometry<double> g = geometries::rear_like();
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const kingpin::Hardpoints<double>& h = g.points;
  for (const auto& t : kTargets) {
    const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    check_circle(h.at(kingpin::PointId::upper_front), h.at(kingpin::PointId::upper_rear),
                 h.at(kingpin::PointId::upper_ball_joint), s.c.ubj);
    check_circle(h.at(kingpin::PointId::lower_front), h.at(kingpin::PointId::lower_rear),
                 h.at(kingpin::PointId::lower_ball_joint), s.c.lbj);
  }
}
