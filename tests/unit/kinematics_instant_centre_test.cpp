// Instant centres: the front-view IC lies on both wishbone planes (each the
// plane through an arm's two pivots and its ball joint) at z = CP_z, the
// side-view IC likewise at x = CP_x, and the roll centre lies on the line
// from the contact point through the front-view IC, at the body's centre
// plane x = -track/2 (fixed to the body: the design contact point is the
// origin), its height counted from the current ground y = CP_y.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::Vec3;

namespace {

// Signed distance of q from the plane through a, b, c.
double plane_distance(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                      const Vec3<double>& q) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double n = std::sqrt(nx * nx + ny * ny + nz * nz);
  return (nx * (q.x - a.x) + ny * (q.y - a.y) + nz * (q.z - a.z)) / n;
}

constexpr double kTargets[][2] = {{-50, 0}, {-20, 10}, {0, 0}, {30, -15}, {60, 0}};

void check_centres(const kingpin::CornerGeometry<double>& g) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const kingpin::Hardpoints<double>& h = g.points;
  for (const auto& t : kTargets) {
    const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    const Vec3<double>& cp = s.c.contact_point;
    CHECK(s.c.front_view_ic.present);
    const Vec3<double> fv = {s.c.front_view_ic.a, s.c.front_view_ic.b, cp.z};
    DOUBLES_EQUAL(0.0,
                  plane_distance(h.at(kingpin::PointId::upper_front),
                                 h.at(kingpin::PointId::upper_rear), s.c.ubj, fv),
                  1e-6);
    DOUBLES_EQUAL(0.0,
                  plane_distance(h.at(kingpin::PointId::lower_front),
                                 h.at(kingpin::PointId::lower_rear), s.c.lbj, fv),
                  1e-6);
    CHECK(s.c.side_view_ic.present);
    const Vec3<double> sv = {cp.x, s.c.side_view_ic.b, s.c.side_view_ic.a};
    DOUBLES_EQUAL(0.0,
                  plane_distance(h.at(kingpin::PointId::upper_front),
                                 h.at(kingpin::PointId::upper_rear), s.c.ubj, sv),
                  1e-6);
    DOUBLES_EQUAL(0.0,
                  plane_distance(h.at(kingpin::PointId::lower_front),
                                 h.at(kingpin::PointId::lower_rear), s.c.lbj, sv),
                  1e-6);
    // Roll centre: (-track/2, CP_y + rc) collinear with CP and the IC.
    CHECK(s.c.roll_centre.present);
    const double rx = -g.track / 2.0 - cp.x;
    const double ry = s.c.roll_centre.a;
    const double ix = fv.x - cp.x;
    const double iy = fv.y - cp.y;
    DOUBLES_EQUAL(0.0, (rx * iy - ry * ix) / std::sqrt(ix * ix + iy * iy), 1e-6);
  }
}

}  // namespace

TEST_GROUP(KinematicsInstantCentres){};

TEST(KinematicsInstantCentres, FsFront) { check_centres(geometries::fs_front()); }

TEST(KinematicsInstantCentres, RearLike) { check_centres(geometries::rear_like()); }

TEST(KinematicsInstantCentres, FsFrontDesignIcIsInboard) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(geometries::fs_front(), k).fault == kingpin::GeometryFault::none);
  const geometries::Solved s = geometries::solve_from_design(k, 0.0, 0.0);
  // Arms converge inboard: the IC is inboard of the contact patch, and the
  // roll centre between the ground and the IC's height.
  CHECK(s.c.front_view_ic.a < -600.0);
  CHECK(s.c.roll_centre.a > 0.0);
  CHECK(s.c.roll_centre.a < s.c.front_view_ic.b);
}

// The defect of issue 11: at +60 mm on the FS front corner the contact point
// is 60.4 mm above the design ground and 1.18 mm outboard; the roll centre
// must be read on the line CP -> IC at the body's centre plane, from the
// ground under the wheel (hand-worked from the printed CP and IC).
TEST(KinematicsInstantCentres, RollCentreFromTheCurrentGroundAtTheCentrePlane) {
  kingpin::Linkage<double> k{};
  const kingpin::CornerGeometry<double> g = geometries::fs_front();
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const geometries::Solved s = geometries::solve_from_design(k, 60.0, 0.0);
  const Vec3<double>& cp = s.c.contact_point;
  CHECK(cp.y > 60.0);
  CHECK(s.c.front_view_ic.present);
  const double slope = (s.c.front_view_ic.b - cp.y) / (s.c.front_view_ic.a - cp.x);
  const double expected = slope * (-600.0 - cp.x);
  CHECK(s.c.roll_centre.present);
  DOUBLES_EQUAL(expected, s.c.roll_centre.a, 1e-9);
  CHECK(s.c.roll_centre.a < -30.0);  // below the ground: the printed 24.7 mm was wrong
}
