// The solver against the independent exact oracle (tests/support), over a
// travel x rack grid, solved from design and marched along whole sweeps.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "support/exact_oracle.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using geometries::distance;
using kingpin::CornerGeometry;
using kingpin::Linkage;

namespace {

constexpr double kPosTol = 1e-4;    // mm
constexpr double kAngleTol = 1e-5;  // deg
constexpr double kLenTol = 1e-4;    // mm, scrub and trail

Linkage<double> linkage_of(const CornerGeometry<double>& g) {
  Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  return k;
}

void check_agrees(const kingpin::Characteristics<double>& c, const oracle::Solution& o) {
  CHECK(o.solved);
  CHECK(c.residual_mm <= 1e-9);
  CHECK(distance(c.ubj, o.pose.ubj) <= kPosTol);
  CHECK(distance(c.lbj, o.pose.lbj) <= kPosTol);
  CHECK(distance(c.tro, o.pose.tro) <= kPosTol);
  CHECK(distance(c.wheel_centre, o.pose.wheel_centre) <= kPosTol);
  CHECK(distance(c.contact_point, o.pose.contact_point) <= kPosTol);
  DOUBLES_EQUAL(o.angles.camber_deg, c.camber_deg, kAngleTol);
  DOUBLES_EQUAL(o.angles.toe_deg, c.toe_deg, kAngleTol);
  DOUBLES_EQUAL(o.angles.caster_deg, c.caster_deg, kAngleTol);
  DOUBLES_EQUAL(o.angles.kpi_deg, c.kpi_deg, kAngleTol);
  DOUBLES_EQUAL(o.angles.steer_deg, c.steer_deg, kAngleTol);
  DOUBLES_EQUAL(o.angles.scrub_mm, c.scrub_mm, kLenTol);
  DOUBLES_EQUAL(o.angles.trail_mm, c.trail_mm, kLenTol);
}

double grid_travel(int i) { return -60.0 + 10.0 * i; }  // i = 0..12
double grid_rack(int j) { return -20.0 + 5.0 * j; }     // j = 0..8

// Every grid point solved from design, as a fresh call would.
void check_grid_from_design(const CornerGeometry<double>& g) {
  const Linkage<double> k = linkage_of(g);
  const oracle::ExactOracle o(g);
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 8; ++j) {
      const geometries::Solved s = geometries::solve_from_design(k, grid_travel(i), grid_rack(j));
      CHECK(s.report.status == kingpin::SolveStatus::ok);
      check_agrees(s.c, o.solve(grid_travel(i), grid_rack(j)));
    }
}

// One pose carried row after row: each target warm-started from the last.
void check_sweep(const CornerGeometry<double>& g) {
  const Linkage<double> k = linkage_of(g);
  const oracle::ExactOracle o(g);
  kingpin::Pose<double> pose = kingpin::design_pose(k);
  kingpin::Target<double> at = {0.0, 0.0};
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 12; ++i) {
      const kingpin::Target<double> to = {grid_travel(i), grid_rack(j)};
      const kingpin::SolveReport<double> r = kingpin::march(k, pose, at, to);
      CHECK(r.status == kingpin::SolveStatus::ok);
      check_agrees(kingpin::characteristics(k, pose, to), o.solve(to.travel, to.rack));
      at = to;
    }
}

}  // namespace

TEST_GROUP(KinematicsOracle){};

// The oracle itself: the design at zero, closed links everywhere it solves.
TEST(KinematicsOracle, OracleReturnsTheDesignAtZero) {
  const CornerGeometry<double> g = geometries::rear_like();
  const oracle::Solution o = oracle::ExactOracle(g).solve(0.0, 0.0);
  CHECK(o.solved);
  CHECK(distance(o.pose.ubj, g.points.at(kingpin::PointId::upper_ball_joint)) <= 1e-12);
  CHECK(distance(o.pose.lbj, g.points.at(kingpin::PointId::lower_ball_joint)) <= 1e-12);
  CHECK(distance(o.pose.tro, g.points.at(kingpin::PointId::tie_rod_outer)) <= 1e-12);
  CHECK(distance(o.pose.wheel_centre, g.points.at(kingpin::PointId::wheel_centre)) <= 1e-12);
  CHECK(distance(o.pose.spin_axis, g.spin_axis) <= 1e-15);
  CHECK(distance(o.pose.contact_point, {0.0, 0.0, 0.0}) <= 1e-12);
  DOUBLES_EQUAL(0.3, o.angles.toe_deg, 1e-12);
  DOUBLES_EQUAL(-1.5, o.angles.camber_deg, 1e-12);
}

TEST(KinematicsOracle, OraclePosesCloseTheLinks) {
  const CornerGeometry<double> g = geometries::rear_like();
  const kingpin::Hardpoints<double>& h = g.points;
  const oracle::ExactOracle o(g);
  const oracle::Solution s = o.solve(45.0, -15.0);
  CHECK(s.solved);
  const oracle::Pose& p = s.pose;
  const kingpin::Vec3<double> tri = {
      h.at(kingpin::PointId::tie_rod_inner).x - 15.0 * g.rack_axis.x,
      h.at(kingpin::PointId::tie_rod_inner).y - 15.0 * g.rack_axis.y,
      h.at(kingpin::PointId::tie_rod_inner).z - 15.0 * g.rack_axis.z};
  const double tol = 1e-10;
  DOUBLES_EQUAL(h.at(kingpin::PointId::wheel_centre).y + 45.0, p.wheel_centre.y, tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_front)),
      distance(p.ubj, h.at(kingpin::PointId::upper_front)), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_rear)),
      distance(p.ubj, h.at(kingpin::PointId::upper_rear)), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_front)),
      distance(p.lbj, h.at(kingpin::PointId::lower_front)), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_rear)),
      distance(p.lbj, h.at(kingpin::PointId::lower_rear)), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::lower_ball_joint)),
      distance(p.ubj, p.lbj), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::upper_ball_joint)),
      distance(p.tro, p.ubj), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::lower_ball_joint)),
      distance(p.tro, p.lbj), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::tie_rod_inner)),
      distance(p.tro, tri), tol);
  DOUBLES_EQUAL(
      distance(h.at(kingpin::PointId::wheel_centre), h.at(kingpin::PointId::lower_ball_joint)),
      distance(p.wheel_centre, p.lbj), tol);
}

TEST(KinematicsOracle, OracleFindsNoSolutionBeyondReach) {
  const oracle::ExactOracle o(geometries::fs_front());
  CHECK_FALSE(o.solve(1000.0, 0.0).solved);
  CHECK_FALSE(o.solve(-1000.0, 0.0).solved);
  CHECK_FALSE(o.solve(0.0, 1000.0).solved);
}

TEST(KinematicsOracle, FsFrontGridFromDesign) { check_grid_from_design(geometries::fs_front()); }

TEST(KinematicsOracle, RearLikeGridFromDesign) { check_grid_from_design(geometries::rear_like()); }

TEST(KinematicsOracle, FsFrontWarmStartedSweep) { check_sweep(geometries::fs_front()); }

TEST(KinematicsOracle, RearLikeWarmStartedSweep) { check_sweep(geometries::rear_like()); }
