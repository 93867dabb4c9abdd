// The coordinate range every engine supports (kMaxCoordinateMm, 5 m each
// way from the design contact patch): geometries outside it are refused by
// both engines alike, geometries inside it give the fixed-point engine the
// double engine's answers (its products never leave Q39.24), and a Newton
// iterate that runs away is reported as overflow, never solved. The scaled
// FS front corners are the cases from issue 10: from x70 on, the fixed
// engine used to report camber +2.008 deg at design where the double engine
// says -1.
#include <math.h>
#include <stdio.h>

#include <string>

#include "common/fixed_convert.hpp"
#include "common/math_double.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "support/fixed_helpers.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::CornerGeometry;
using kingpin::GeometryFault;
using kingpin::Linkage;
using kingpin::PointId;
using kingpin::Vec3;
using kingpin::fixed::Fixed;
using kingpin::host::to_double;
using kingpin::host::to_fixed;

namespace {

// Every point and length of the FS front corner times k (the angles, and
// the contact point at the origin, are unchanged by scaling).
CornerGeometry<double> scaled(double k) {
  CornerGeometry<double> g = geometries::fs_front();
  for (Vec3<double>& p : g.points.point) p = k * p;
  g.wheel_radius *= k;
  g.track *= k;
  return g;
}

kingpin::GeometryCheck<double> check_double(const CornerGeometry<double>& g) {
  Linkage<double> k{};
  return kingpin::make_linkage(g, k);
}

kingpin::GeometryCheck<Fixed> check_fixed(const CornerGeometry<double>& g) {
  Linkage<Fixed> k{};
  return kingpin::make_linkage(to_fixed(g), k);
}

}  // namespace

TEST_GROUP(CoordinateRange){};

// Issue 10's cases: x65 (the last the fixed engine still got right), x70
// (where it broke), x100 (camber +2.008 at design) and x1000 (where even
// the double engine misjudged its reach) are all outside the range, and
// both engines refuse them naming the first point outside.
TEST(CoordinateRange, ScaledFrontCornersOutsideTheRangeAreRefused) {
  for (double k : {65.0, 70.0, 100.0, 1000.0}) {
    const CornerGeometry<double> g = scaled(k);
    const kingpin::GeometryCheck<double> d = check_double(g);
    const kingpin::GeometryCheck<Fixed> f = check_fixed(g);
    LONGS_EQUAL(static_cast<int>(GeometryFault::out_of_range), static_cast<int>(d.fault));
    LONGS_EQUAL(static_cast<int>(GeometryFault::out_of_range), static_cast<int>(f.fault));
    LONGS_EQUAL(static_cast<int>(PointId::upper_front), static_cast<int>(d.point_a));
    LONGS_EQUAL(static_cast<int>(PointId::upper_front), static_cast<int>(f.point_a));
    DOUBLES_EQUAL(-330.0 * k, d.value, 1e-9);
    DOUBLES_EQUAL(-330.0 * k, to_double(f.value), 1e-6);
  }
}

// Each coordinate of each point, one step past the range either way, is
// refused by both engines with that point named; on the edge it is not a
// range fault (other checks may still object to the moved point).
TEST(CoordinateRange, EveryCoordinateOfEveryPointIsChecked) {
  const double limit = kingpin::kMaxCoordinateMm;
  for (int i = 0; i < kingpin::kPointCount; ++i)
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {-1.0, 1.0}) {
        CornerGeometry<double> g = geometries::fs_front();
        Vec3<double>& p = g.points.point[i];
        double& c = axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
        c = sign * (limit + 0.001);
        const kingpin::GeometryCheck<double> d = check_double(g);
        const kingpin::GeometryCheck<Fixed> f = check_fixed(g);
        LONGS_EQUAL(static_cast<int>(GeometryFault::out_of_range), static_cast<int>(d.fault));
        LONGS_EQUAL(static_cast<int>(GeometryFault::out_of_range), static_cast<int>(f.fault));
        LONGS_EQUAL(i, static_cast<int>(d.point_a));
        LONGS_EQUAL(i, static_cast<int>(f.point_a));
        c = sign * limit;
        CHECK(check_double(g).fault != GeometryFault::out_of_range);
        CHECK(check_fixed(g).fault != GeometryFault::out_of_range);
      }
  // Without a damper its points are not looked at.
  CornerGeometry<double> g = geometries::fs_front();
  g.has_damper = false;
  g.points.at(kingpin::PointId::damper_chassis) = {1e6, 0, 0};
  LONGS_EQUAL(0, static_cast<int>(check_double(g).fault));
}

// At the range's edge (x10.4: the damper's chassis mount at 4,992 mm) the
// fixed-point engine holds the double engine to the core's budget over
// the scaled domain: angles 0.002 deg, positions 0.01 mm.
TEST(CoordinateRange, FixedEngineHoldsTheDoubleAtTheEdgeOfTheRange) {
  const double k = 10.4;
  const CornerGeometry<double> g = scaled(k);
  Linkage<double> kd{};
  Linkage<Fixed> kf{};
  LONGS_EQUAL(0, static_cast<int>(kingpin::make_linkage(g, kd).fault));
  LONGS_EQUAL(0, static_cast<int>(kingpin::make_linkage(to_fixed(g), kf).fault));
  double worst_angle = 0.0, worst_point = 0.0;
  for (double travel : {-600.0, -300.0, 0.0, 250.0, 600.0})
    for (double rack : {-200.0, 0.0, 150.0, 200.0}) {
      kingpin::Pose<double> pd = kingpin::design_pose(kd);
      kingpin::Pose<Fixed> pf = kingpin::design_pose(kf);
      CHECK(kingpin::march(kd, pd, {0.0, 0.0}, {travel, rack}).status == kingpin::SolveStatus::ok);
      CHECK(kingpin::march(kf, pf, {Fixed(), Fixed()}, {to_fixed(travel), to_fixed(rack)}).status ==
            kingpin::SolveStatus::ok);
      const kingpin::Alignment<double> ad = kingpin::alignment(kd, pd);
      const kingpin::Alignment<Fixed> af = kingpin::alignment(kf, pf);
      const double angles[4][2] = {{ad.camber_deg, to_double(af.camber_deg)},
                                   {ad.toe_deg, to_double(af.toe_deg)},
                                   {ad.caster_deg, to_double(af.caster_deg)},
                                   {ad.kpi_deg, to_double(af.kpi_deg)}};
      for (const auto& a : angles) worst_angle = fmax(worst_angle, fabs(a[0] - a[1]));
      const Vec3<double> points[4][2] = {{pd.ubj, to_double(pf.ubj)},
                                         {pd.lbj, to_double(pf.lbj)},
                                         {pd.tro, to_double(pf.tro)},
                                         {ad.contact_point, to_double(af.contact_point)}};
      for (const auto& p : points)
        worst_point = fmax(worst_point, geometries::distance(p[0], p[1]));
    }
  char buf[120];
  snprintf(buf, sizeof buf, "x%.1f: fixed vs double, worst angle %.2e deg, worst point %.2e mm", k,
           worst_angle, worst_point);
  UT_PRINT(buf);
  CHECK(worst_angle <= 0.002);
  CHECK(worst_point <= 0.01);
}

// A target so far away that the first Newton step leaves +-kMaxPoseMm: both
// engines report overflow and leave the pose at the last solved sub-step.
TEST(CoordinateRange, RunawayIterateIsReportedAsOverflow) {
  const CornerGeometry<double> g = geometries::fs_front();
  Linkage<double> kd{};
  Linkage<Fixed> kf{};
  CHECK(kingpin::make_linkage(g, kd).fault == GeometryFault::none);
  CHECK(kingpin::make_linkage(to_fixed(g), kf).fault == GeometryFault::none);
  kingpin::Pose<double> pd = kingpin::design_pose(kd);
  kingpin::Pose<Fixed> pf = kingpin::design_pose(kf);
  const kingpin::SolveReport<double> rd = kingpin::march(kd, pd, {0.0, 0.0}, {1e8, 0.0});
  const kingpin::SolveReport<Fixed> rf =
      kingpin::march(kf, pf, {Fixed(), Fixed()}, {to_fixed(1e8), Fixed()});
  LONGS_EQUAL(static_cast<int>(kingpin::SolveStatus::overflow), static_cast<int>(rd.status));
  LONGS_EQUAL(static_cast<int>(kingpin::SolveStatus::overflow), static_cast<int>(rf.status));
  LONGS_EQUAL(1, rf.substeps);  // the first sub-step already ran away
  CHECK(to_double(pf.ubj.y) == g.points.at(kingpin::PointId::upper_ball_joint).y ||
        fabs(to_double(pf.ubj.y) - g.points.at(kingpin::PointId::upper_ball_joint).y) < 1e-6);
  // Newton's method alone, from design straight to the far target.
  kingpin::SolveStatus status = kingpin::SolveStatus::ok;
  kingpin::Pose<Fixed> p = kingpin::design_pose(kf);
  LONGS_EQUAL(-1, kingpin::newton(kf, p, {to_fixed(1e8), Fixed()}, status));
  LONGS_EQUAL(static_cast<int>(kingpin::SolveStatus::overflow), static_cast<int>(status));
  p = kingpin::design_pose(kf);
  LONGS_EQUAL(-1, kingpin::chord_newton(kf, p, {to_fixed(1e8), Fixed()}, status));
  LONGS_EQUAL(static_cast<int>(kingpin::SolveStatus::overflow), static_cast<int>(status));
}

// The fixed engine's instant centres and roll centre against the double
// engine's on the FS front corner: they were formed from products of
// four lengths (plane normals squared) and came out hundreds of mm off at
// every pose (front-view IC x -426 mm where the double engine says -1745).
// An instant centre lies far out on nearly parallel lines, so it is held
// to a tolerance relative to its distance from the contact point.
TEST(CoordinateRange, FixedInstantCentresHoldTheDouble) {
  const CornerGeometry<double> g = geometries::fs_front();
  Linkage<double> kd{};
  Linkage<Fixed> kf{};
  CHECK(kingpin::make_linkage(g, kd).fault == GeometryFault::none);
  CHECK(kingpin::make_linkage(to_fixed(g), kf).fault == GeometryFault::none);
  double worst = 0.0;  // error / (1 + distance from the contact point)
  for (double travel = -60.0; travel <= 60.0; travel += 15.0)
    for (double rack = -20.0; rack <= 20.0; rack += 10.0) {
      kingpin::Pose<double> pd = kingpin::design_pose(kd);
      kingpin::Pose<Fixed> pf = kingpin::design_pose(kf);
      CHECK(kingpin::march(kd, pd, {0.0, 0.0}, {travel, rack}).status == kingpin::SolveStatus::ok);
      CHECK(kingpin::march(kf, pf, {Fixed(), Fixed()}, {to_fixed(travel), to_fixed(rack)}).status ==
            kingpin::SolveStatus::ok);
      const kingpin::Characteristics<double> cd = kingpin::characteristics(kd, pd, {travel, rack});
      const kingpin::Characteristics<double> cf = kingpin::host::to_double(
          kingpin::characteristics(kf, pf, {to_fixed(travel), to_fixed(rack)}));
      const kingpin::Optional2<double> pairs[3][2] = {{cd.front_view_ic, cf.front_view_ic},
                                                      {cd.side_view_ic, cf.side_view_ic},
                                                      {cd.roll_centre, cf.roll_centre}};
      for (const auto& p : pairs) {
        CHECK(p[0].present && p[1].present);
        const double size = 1.0 + hypot(p[0].a, p[0].b);
        worst = fmax(worst, fmax(fabs(p[0].a - p[1].a), fabs(p[0].b - p[1].b)) / size);
      }
    }
  char buf[100];
  snprintf(buf, sizeof buf, "fixed vs double instant centres: worst error %.2e x (1 + distance)",
           worst);
  UT_PRINT(buf);
  CHECK(worst <= 1e-5);  // 0.01 mm per metre
}
