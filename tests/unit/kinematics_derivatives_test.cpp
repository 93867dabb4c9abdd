// Derivatives: the solver's analytic motion ratio against a central finite
// difference of the damper length, its camber gain against the oracle's,
// the contact point's rate with travel against the oracle's positions,
// and the pose's rates (pose_rates.hpp) against the oracle's poses.
#include <cmath>
#include <cstdio>

#include "common/fixed_convert.hpp"
#include "common/math_double.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/alignment_rate.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/pose_rates.hpp"
#include "kinematics/travel_rate.hpp"
#include "support/exact_oracle.hpp"
#include "support/fixed_helpers.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::CornerGeometry;

namespace {

// Damper length at an oracle pose: the design arm point turned with its
// arm by the angle the oracle found for that arm's ball joint.
double damper_length(const oracle::ExactOracle& o, const CornerGeometry<double>& g,
                     const oracle::Solution& s) {
  CHECK(s.solved);
  const kingpin::Vec3<double> arm =
      g.damper_carrier == kingpin::Body::lower_arm
          ? o.on_lower_arm(g.points.at(kingpin::PointId::damper_arm_point), s.pose)
          : o.on_upper_arm(g.points.at(kingpin::PointId::damper_arm_point), s.pose);
  return geometries::distance(arm, g.points.at(kingpin::PointId::damper_chassis));
}

void check_motion_ratio(const CornerGeometry<double>& g) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const oracle::ExactOracle o(g);
  const double h = 0.01;  // mm: truncation ~1e-10, rounding ~1e-11
  const double targets[][2] = {{-50, 0}, {-20, 15}, {0, 0}, {25, -10}, {55, 20}};
  for (const auto& t : targets) {
    const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
    CHECK(s.report.status == kingpin::SolveStatus::ok);
    CHECK(s.c.motion_ratio.present);
    const double fd = (damper_length(o, g, o.solve(t[0] + h, t[1])) -
                       damper_length(o, g, o.solve(t[0] - h, t[1]))) /
                      (2.0 * h);
    DOUBLES_EQUAL(fd, s.c.motion_ratio.a, 1e-6);
  }
}

}  // namespace

TEST_GROUP(KinematicsDerivatives){};

TEST(KinematicsDerivatives, MotionRatioLowerArmDamper) {
  check_motion_ratio(geometries::fs_front());
}

TEST(KinematicsDerivatives, MotionRatioUpperArmDamper) {
  check_motion_ratio(geometries::rear_like());
}

TEST(KinematicsDerivatives, NoDamperNoMotionRatio) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(geometries::parallelogram(), k).fault ==
        kingpin::GeometryFault::none);
  CHECK_FALSE(geometries::solve_from_design(k, 10.0, 0.0).c.motion_ratio.present);
}

// Camber gain (deg/mm) by central difference of solver and oracle camber.
TEST(KinematicsDerivatives, CamberGainMatchesOracle) {
  const CornerGeometry<double> g = geometries::fs_front();
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const oracle::ExactOracle o(g);
  const double h = 0.5;
  for (int i = -2; i <= 2; ++i) {
    const double travel = 25.0 * i;
    const double solver = (geometries::solve_from_design(k, travel + h, 0.0).c.camber_deg -
                           geometries::solve_from_design(k, travel - h, 0.0).c.camber_deg) /
                          (2.0 * h);
    const double exact =
        (o.solve(travel + h, 0.0).angles.camber_deg - o.solve(travel - h, 0.0).angles.camber_deg) /
        (2.0 * h);
    DOUBLES_EQUAL(exact, solver, 1e-8);
    // Shorter upper arm: the wheel leans in (camber goes negative) in bump.
    CHECK(solver < 0.0);
  }
}

// dCP/dtravel (the vehicle's axle conditions need it) against a central
// difference of the independent oracle's contact point.
void check_contact_point_rate(const CornerGeometry<double>& g) {
  kingpin::Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  const oracle::ExactOracle o(g);
  const double h = 0.01;
  const double targets[][2] = {{-50, 0}, {-20, 15}, {0, 0}, {25, -10}, {55, 20}};
  for (const auto& t : targets) {
    const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
    kingpin::Vec3<double> rate{};
    CHECK(kingpin::contact_point_rate(k, s.pose, t[1], rate));
    const oracle::Solution up = o.solve(t[0] + h, t[1]);
    const oracle::Solution down = o.solve(t[0] - h, t[1]);
    CHECK(up.solved && down.solved);
    DOUBLES_EQUAL((up.pose.contact_point.x - down.pose.contact_point.x) / (2 * h), rate.x, 1e-6);
    DOUBLES_EQUAL((up.pose.contact_point.y - down.pose.contact_point.y) / (2 * h), rate.y, 1e-6);
    DOUBLES_EQUAL((up.pose.contact_point.z - down.pose.contact_point.z) / (2 * h), rate.z, 1e-6);
  }
}

TEST(KinematicsDerivatives, ContactPointRateFsFront) {
  check_contact_point_rate(geometries::fs_front());
}

TEST(KinematicsDerivatives, ContactPointRateRearLike) {
  check_contact_point_rate(geometries::rear_like());
}

// pose_rates(): the implicit-function theorem's d pose / d travel and
// d pose / d rack against central differences of the oracle's poses, in
// double and in the core's fixed point (which the tables' edge slopes use).
TEST(KinematicsDerivatives, PoseRatesMatchTheOracle) {
  for (const CornerGeometry<double>& g : {geometries::fs_front(), geometries::rear_like()}) {
    kingpin::Linkage<double> k{};
    CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
    kingpin::Linkage<kingpin::fixed::Fixed> kf{};
    CHECK(kingpin::make_linkage(kingpin::host::to_fixed(g), kf).fault ==
          kingpin::GeometryFault::none);
    const oracle::ExactOracle o(g);
    const double h = 0.01;
    const double targets[][2] = {{-50, -18}, {-20, 15}, {0, 0}, {25, -10}, {55, 20}};
    for (const auto& t : targets) {
      const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
      CHECK(s.report.status == kingpin::SolveStatus::ok);
      kingpin::Pose<double> per_travel{}, per_rack{};
      CHECK(kingpin::pose_rates(k, s.pose, t[1], per_travel, &per_rack));
      const kingpin::Pose<kingpin::fixed::Fixed> pf = {kingpin::host::to_fixed(s.pose.ubj),
                                                       kingpin::host::to_fixed(s.pose.lbj),
                                                       kingpin::host::to_fixed(s.pose.tro)};
      kingpin::Pose<kingpin::fixed::Fixed> ft{}, fr{};
      CHECK(kingpin::pose_rates(kf, pf, kingpin::host::to_fixed(t[1]), ft, &fr));
      const oracle::Solution tp = o.solve(t[0] + h, t[1]), tm = o.solve(t[0] - h, t[1]);
      const oracle::Solution rp = o.solve(t[0], t[1] + h), rm = o.solve(t[0], t[1] - h);
      const kingpin::Vec3<double> want[6] = {(1.0 / (2 * h)) * (tp.pose.ubj - tm.pose.ubj),
                                             (1.0 / (2 * h)) * (tp.pose.lbj - tm.pose.lbj),
                                             (1.0 / (2 * h)) * (tp.pose.tro - tm.pose.tro),
                                             (1.0 / (2 * h)) * (rp.pose.ubj - rm.pose.ubj),
                                             (1.0 / (2 * h)) * (rp.pose.lbj - rm.pose.lbj),
                                             (1.0 / (2 * h)) * (rp.pose.tro - rm.pose.tro)};
      const kingpin::Vec3<double> got[6] = {per_travel.ubj, per_travel.lbj, per_travel.tro,
                                            per_rack.ubj,   per_rack.lbj,   per_rack.tro};
      const kingpin::Vec3<kingpin::fixed::Fixed> got_fixed[6] = {ft.ubj, ft.lbj, ft.tro,
                                                                 fr.ubj, fr.lbj, fr.tro};
      for (int i = 0; i < 6; ++i) {
        CHECK(geometries::distance(want[i], got[i]) < 1e-6);
        CHECK(geometries::distance(want[i], kingpin::host::to_double(got_fixed[i])) < 1e-5);
      }
    }
  }
}

// alignment_rate(): the closed-form derivative of the alignment along the
// pose's rates against central differences of the solved alignment, in
// double (to 1e-7 per mm) and in fixed point (to 1e-5 deg/mm and 1e-4
// mm/mm: at a spline end of up to 6 mm that moves the tables' values by a
// hundredth of their budget at most).
TEST(KinematicsDerivatives, AlignmentRatesMatchCentralDifferences) {
  double worst_fixed[2] = {0.0, 0.0};  // angles, lengths
  for (const CornerGeometry<double>& g : {geometries::fs_front(), geometries::rear_like()}) {
    kingpin::Linkage<double> k{};
    CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
    kingpin::Linkage<kingpin::fixed::Fixed> kf{};
    CHECK(kingpin::make_linkage(kingpin::host::to_fixed(g), kf).fault ==
          kingpin::GeometryFault::none);
    const double h = 1e-3;
    const double targets[][2] = {{-50, -18}, {-20, 15}, {0, 0}, {25, -10}, {55, 20}};
    auto values = [](const kingpin::Alignment<double>& a, double(&v)[6]) {
      const double all[6] = {a.camber_deg, a.toe_deg,  a.caster_deg,
                             a.kpi_deg,    a.scrub_mm, a.trail_mm};
      for (int q = 0; q < 6; ++q) v[q] = all[q];
    };
    for (const auto& t : targets) {
      const geometries::Solved s = geometries::solve_from_design(k, t[0], t[1]);
      kingpin::Pose<double> per_travel{}, per_rack{};
      CHECK(kingpin::pose_rates(k, s.pose, t[1], per_travel, &per_rack));
      const kingpin::Pose<kingpin::fixed::Fixed> pf = {kingpin::host::to_fixed(s.pose.ubj),
                                                       kingpin::host::to_fixed(s.pose.lbj),
                                                       kingpin::host::to_fixed(s.pose.tro)};
      kingpin::Pose<kingpin::fixed::Fixed> ft{}, fr{};
      CHECK(kingpin::pose_rates(kf, pf, kingpin::host::to_fixed(t[1]), ft, &fr));
      for (int axis = 0; axis < 2; ++axis) {
        const double dt = axis == 0 ? h : 0.0, dr = axis == 0 ? 0.0 : h;
        double a[6], b[6];
        values(geometries::solve_from_design(k, t[0] + dt, t[1] + dr).c, a);
        values(geometries::solve_from_design(k, t[0] - dt, t[1] - dr).c, b);
        const kingpin::AlignmentRate<double> rd =
            kingpin::alignment_rate(k, s.pose, axis == 0 ? per_travel : per_rack);
        const kingpin::AlignmentRate<kingpin::fixed::Fixed> rf =
            kingpin::alignment_rate(kf, pf, axis == 0 ? ft : fr);
        const double got[6] = {rd.camber_deg, rd.toe_deg,  rd.caster_deg,
                               rd.kpi_deg,    rd.scrub_mm, rd.trail_mm};
        const kingpin::fixed::Fixed gotf[6] = {rf.camber_deg, rf.toe_deg,  rf.caster_deg,
                                               rf.kpi_deg,    rf.scrub_mm, rf.trail_mm};
        for (int q = 0; q < 6; ++q) {
          const double fd = (a[q] - b[q]) / (2 * h);
          DOUBLES_EQUAL(fd, got[q], 1e-7);
          const double fixed_error = fabs(fd - kingpin::host::to_double(gotf[q]));
          worst_fixed[q < 4 ? 0 : 1] = fmax(worst_fixed[q < 4 ? 0 : 1], fixed_error);
          CHECK(fixed_error <= (q < 4 ? 1e-5 : 1e-4));
        }
      }
    }
  }
  char buf[120];
  snprintf(buf, sizeof buf, "fixed-point alignment rates: worst %.2e deg/mm, %.2e mm/mm",
           worst_fixed[0], worst_fixed[1]);
  UT_PRINT(buf);
}
