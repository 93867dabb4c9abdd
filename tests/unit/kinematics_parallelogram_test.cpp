// Closed form: equal, parallel arms in front view with a parallel, equal tie
// rod. The upright translates on a circle of the arm length without turning,
// so camber and KPI never change and the instant centres do not exist.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/exact_oracle.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::Vec3;

namespace {

Vec3<double> minus(const Vec3<double>& a, const Vec3<double>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

}  // namespace

TEST_GROUP(KinematicsParallelogram) {
  kingpin::CornerGeometry<double> g = geometries::parallelogram();
  kingpin::Linkage<double> k{};
  void setup() override {
    CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  }
};

TEST(KinematicsParallelogram, CamberAndKpiStayPut) {
  for (int i = -6; i <= 6; ++i) {
    const geometries::Solved s = geometries::solve_from_design(k, 10.0 * i, 0.0);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    DOUBLES_EQUAL(0.0, s.c.camber_deg, 1e-9);
    DOUBLES_EQUAL(0.0, s.c.kpi_deg, 1e-9);  // upright stays vertical
    DOUBLES_EQUAL(0.0, s.c.toe_deg, 1e-9);
    DOUBLES_EQUAL(0.0, s.c.caster_deg, 1e-9);
  }
}

TEST(KinematicsParallelogram, InstantCentresAreAbsent) {
  for (int i = -6; i <= 6; ++i) {
    const geometries::Solved s = geometries::solve_from_design(k, 10.0 * i, 0.0);
    CHECK_FALSE(s.c.front_view_ic.present);
    CHECK_FALSE(s.c.side_view_ic.present);
  }
}

// With the IC at infinity the roll centre is still defined: the line from
// the contact point parallel to the arms, read at the centre plane
// x = -track/2 = -600. The arms (280 long about x = -300) lie at slope
// travel / sqrt(280^2 - travel^2); the contact point moves with the upright,
// so it sits at x = sqrt(280^2 - travel^2) - 280. On the ground at design.
TEST(KinematicsParallelogram, RollCentreOfParallelArms) {
  for (int i = -6; i <= 6; ++i) {
    const double travel = 10.0 * i;
    const double run = std::sqrt(280.0 * 280.0 - travel * travel);
    const double cp_x = run - 280.0;
    const geometries::Solved s = geometries::solve_from_design(k, travel, 0.0);
    CHECK(s.c.roll_centre.present);
    DOUBLES_EQUAL(travel / run * (-600.0 - cp_x), s.c.roll_centre.a, 1e-9);
    CHECK(s.c.front_view_parallel.present);
    DOUBLES_EQUAL(travel / run, s.c.front_view_parallel.b / s.c.front_view_parallel.a, 1e-12);
    // Side view: the arms' pivot axes run along Z, so their lines are level.
    CHECK(s.c.side_view_parallel.present);
    DOUBLES_EQUAL(0.0, s.c.side_view_parallel.b / s.c.side_view_parallel.a, 1e-12);
  }
  DOUBLES_EQUAL(0.0, geometries::solve_from_design(k, 0.0, 0.0).c.roll_centre.a, 0.0);
}

// Every upright point moves by the same vector: the LBJ's displacement on a
// circle of radius 280 about (x, y) = (-300, 100), which for a rise of
// `travel` is dx = sqrt(280^2 - travel^2) - 280, dy = travel, dz = 0.
TEST(KinematicsParallelogram, UprightOnlyTranslates) {
  const kingpin::Hardpoints<double>& h = g.points;
  for (int i = -6; i <= 6; ++i) {
    const double travel = 10.0 * i;
    const Vec3<double> shift = {std::sqrt(280.0 * 280.0 - travel * travel) - 280.0, travel, 0.0};
    const geometries::Solved s = geometries::solve_from_design(k, travel, 0.0);
    const Vec3<double> moved[4] = {minus(s.c.ubj, h.at(kingpin::PointId::upper_ball_joint)),
                                   minus(s.c.lbj, h.at(kingpin::PointId::lower_ball_joint)),
                                   minus(s.c.tro, h.at(kingpin::PointId::tie_rod_outer)),
                                   minus(s.c.wheel_centre, h.at(kingpin::PointId::wheel_centre))};
    for (const Vec3<double>& m : moved) CHECK(geometries::distance(m, shift) <= 1e-9);
    const Vec3<double> spin = kingpin::spin_axis_of(k, s.pose);
    CHECK(geometries::distance(spin, g.spin_axis) <= 1e-12);
    // Contact point and steering-axis ground point shift alike: scrub is
    // the design's 20 mm and trail 0.
    DOUBLES_EQUAL(20.0, s.c.scrub_mm, 1e-9);
    DOUBLES_EQUAL(0.0, s.c.trail_mm, 1e-9);
  }
}

// The oracle knows the closed form too (a check of the oracle itself).
TEST(KinematicsParallelogram, OracleAgreesWithClosedForm) {
  const oracle::ExactOracle o(g);
  for (int i = -6; i <= 6; ++i) {
    const double travel = 10.0 * i;
    const oracle::Solution s = o.solve(travel, 0.0);
    CHECK(s.solved);
    DOUBLES_EQUAL(std::sqrt(280.0 * 280.0 - travel * travel) - 300.0, s.pose.lbj.x, 1e-9);
    DOUBLES_EQUAL(0.0, s.angles.camber_deg, 1e-9);
    DOUBLES_EQUAL(std::asin(travel / 280.0), -s.pose.theta_rad, 1e-12);
  }
}

// Steering at zero travel turns the upright about its vertical steering axis
// x = -20, so the contact point circles the axis' ground point G at the
// 20 mm scrub radius. Along the body's axes the offset CP - G = 20 (cos d,
// -sin d) shares itself between scrub and trail (d the steer angle, the
// front of this left wheel turned outboard); along the wheel's own heading
// it stays 20 mm of scrub and no trail.
TEST(KinematicsParallelogram, ScrubAndTrailAlongTheHeading) {
  constexpr double kRad = 3.14159265358979323846 / 180.0;
  for (int i = -4; i <= 4; ++i) {
    const geometries::Solved s = geometries::solve_from_design(k, 0.0, 5.0 * i);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    const double d = s.c.steer_deg * kRad;
    if (i != 0) CHECK(std::fabs(s.c.steer_deg) > 1.0);
    DOUBLES_EQUAL(20.0 * std::cos(d), s.c.scrub_mm, 1e-9);
    DOUBLES_EQUAL(20.0 * std::sin(d), s.c.trail_mm, 1e-9);
    DOUBLES_EQUAL(20.0, s.c.scrub_heading_mm, 1e-9);
    DOUBLES_EQUAL(0.0, s.c.trail_heading_mm, 1e-9);
  }
}
