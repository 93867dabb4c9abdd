// make_linkage() rejects each kind of unsolvable design with the right
// fault and the right points.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::CornerGeometry;
using kingpin::GeometryCheck;
using kingpin::GeometryFault;
using kingpin::PointId;

namespace {

GeometryCheck<double> check(const CornerGeometry<double>& g) {
  kingpin::Linkage<double> k{};
  return kingpin::make_linkage(g, k);
}

void expect(const CornerGeometry<double>& g, GeometryFault f, PointId a, PointId b) {
  const GeometryCheck<double> c = check(g);
  LONGS_EQUAL(static_cast<int>(f), static_cast<int>(c.fault));
  LONGS_EQUAL(static_cast<int>(a), static_cast<int>(c.point_a));
  LONGS_EQUAL(static_cast<int>(b), static_cast<int>(c.point_b));
}

}  // namespace

TEST_GROUP(KinematicsGeometryFault) { CornerGeometry<double> g = geometries::fs_front(); };

TEST(KinematicsGeometryFault, TestGeometriesAreValid) {
  LONGS_EQUAL(0, static_cast<int>(check(geometries::fs_front()).fault));
  LONGS_EQUAL(0, static_cast<int>(check(geometries::rear_like()).fault));
  LONGS_EQUAL(0, static_cast<int>(check(geometries::parallelogram()).fault));
}

TEST(KinematicsGeometryFault, CoincidentPointsNameThePair) {
  g.points.at(kingpin::PointId::tie_rod_outer) = g.points.at(kingpin::PointId::upper_ball_joint);
  g.points.at(kingpin::PointId::tie_rod_outer).x += 0.0005;  // closer than min_separation
  expect(g, GeometryFault::coincident_points, PointId::upper_ball_joint, PointId::tie_rod_outer);
  DOUBLES_EQUAL(0.0005, check(g).value, 1e-12);
  g = geometries::fs_front();
  g.points.at(kingpin::PointId::lower_rear) = g.points.at(kingpin::PointId::lower_front);
  expect(g, GeometryFault::coincident_points, PointId::lower_front, PointId::lower_rear);
}

TEST(KinematicsGeometryFault, BallJointOnItsAxis) {
  // Midpoint of the pivots: on the axis, clear of every other point.
  const kingpin::Vec3<double> mid = {-330, 285, -10};
  g.points.at(kingpin::PointId::upper_ball_joint) = mid;
  expect(g, GeometryFault::ball_joint_on_axis, PointId::upper_ball_joint, PointId::upper_front);
  g = geometries::fs_front();
  g.points.at(kingpin::PointId::lower_ball_joint) = {-360, 122.5, -5};
  expect(g, GeometryFault::ball_joint_on_axis, PointId::lower_ball_joint, PointId::lower_front);
}

TEST(KinematicsGeometryFault, TieRodOuterOnTheKingpinAxis) {
  // LBJ + 0.4 k, k = (-15, 205, -15).
  g.points.at(kingpin::PointId::tie_rod_outer) = {-26, 197, -1};
  expect(g, GeometryFault::upright_degenerate, PointId::tie_rod_outer, PointId::upper_ball_joint);
}

TEST(KinematicsGeometryFault, SteeringAxisDownward) {
  g.points.at(kingpin::PointId::upper_ball_joint).y = 100.0;  // below the LBJ at 115
  expect(g, GeometryFault::steering_axis_downward, PointId::upper_ball_joint,
         PointId::lower_ball_joint);
  DOUBLES_EQUAL(-15.0, check(g).value, 1e-12);
}

TEST(KinematicsGeometryFault, BadWheelRadius) {
  g.wheel_radius = 0.0;
  expect(g, GeometryFault::bad_wheel_radius, PointId::wheel_centre, PointId::wheel_centre);
  g.wheel_radius = -228.0;
  expect(g, GeometryFault::bad_wheel_radius, PointId::wheel_centre, PointId::wheel_centre);
}

TEST(KinematicsGeometryFault, NonUnitAxes) {
  g.rack_axis = {1.0, 0.1, 0.0};  // |a|^2 = 1.01
  expect(g, GeometryFault::bad_rack_axis, PointId::tie_rod_inner, PointId::tie_rod_inner);
  g = geometries::fs_front();
  g.spin_axis = {0.9, 0.0, 0.0};
  expect(g, GeometryFault::bad_spin_axis, PointId::wheel_centre, PointId::wheel_centre);
}

TEST(KinematicsGeometryFault, BadTrack) {
  g.track = 0.0;
  expect(g, GeometryFault::bad_track, PointId::wheel_centre, PointId::wheel_centre);
  g.has_track = false;  // ignored when absent
  LONGS_EQUAL(0, static_cast<int>(check(g).fault));
}

TEST(KinematicsGeometryFault, ContactPointOffOrigin) {
  g.points.at(kingpin::PointId::wheel_centre).x += 5.0;
  expect(g, GeometryFault::contact_point_off_origin, PointId::wheel_centre, PointId::wheel_centre);
  DOUBLES_EQUAL(5.0, check(g).value, 1e-9);
}

TEST(KinematicsGeometryFault, DamperOfZeroLength) {
  g.points.at(kingpin::PointId::damper_arm_point) = g.points.at(kingpin::PointId::damper_chassis);
  expect(g, GeometryFault::damper_degenerate, PointId::damper_chassis, PointId::damper_arm_point);
  g.has_damper = false;  // ignored when absent
  LONGS_EQUAL(0, static_cast<int>(check(g).fault));
}

TEST(KinematicsGeometryFault, DesignLocked) {
  expect(geometries::locked(), GeometryFault::design_locked, PointId::upper_ball_joint,
         PointId::lower_ball_joint);
}

// linkage.hpp documents damper_degenerate for an arm point on the pivot axis
// too, but make_linkage() only checks the damper's length. Enable this when
// the check exists (or drop it with the comment).
TEST(KinematicsGeometryFault, DamperArmPointOnThePivotAxis) {
  g.points.at(kingpin::PointId::damper_arm_point) = {-360, 122.5,
                                                     -5};  // midpoint of the lower pivots
  expect(g, GeometryFault::damper_degenerate, PointId::damper_arm_point, PointId::lower_front);
}
