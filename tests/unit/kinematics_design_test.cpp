// The FS front corner at design, worked by hand from its coordinates.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

}  // namespace

TEST_GROUP(KinematicsDesign) {
  kingpin::Linkage<double> k{};
  geometries::Solved s{};
  void setup() override {
    CHECK(kingpin::make_linkage(geometries::fs_front(), k).fault == kingpin::GeometryFault::none);
    s = geometries::solve_from_design(k, 0.0, 0.0);
  }
};

TEST(KinematicsDesign, SolvesInPlace) {
  CHECK(s.report.status == kingpin::SolveStatus::ok);
  LONGS_EQUAL(0, s.report.iterations);  // the design already closes
  CHECK(s.c.residual_mm <= 1e-12);
}

// k = UBJ - LBJ = (-35+20, 320-115, -10-5) = (-15, 205, -15), so
// caster = atan2(-k_z, k_y) = atan(15/205) and KPI = atan2(-k_x, k_y) =
// atan(15/205). s0 = (cos 1, sin 1, 0): camber = -asin(sin 1) = -1, toe 0.
TEST(KinematicsDesign, Angles) {
  DOUBLES_EQUAL(std::atan(15.0 / 205.0) * kDeg, s.c.caster_deg, 1e-12);
  DOUBLES_EQUAL(std::atan(15.0 / 205.0) * kDeg, s.c.kpi_deg, 1e-12);
  DOUBLES_EQUAL(-1.0, s.c.camber_deg, 1e-12);
  DOUBLES_EQUAL(0.0, s.c.toe_deg, 1e-12);
  DOUBLES_EQUAL(0.0, s.c.steer_deg, 1e-12);
}

// d = (-Y + s_y s)/cos 1 = (sin 1, -cos 1, 0), R = 228/cos 1, so
// CP = WC + R d = (-228 tan 1 + 228 tan 1, 228 - 228, 0) = 0 up to rounding.
// Steering axis at CP height: G = LBJ + t k, t = (CP_y - 115)/205 ~ -115/205:
// G_x = -20 + 15*115/205 = -2375/205, G_z = 5 + 15*115/205 = 2750/205, so
// scrub = CP_x - G_x = 2375/205 = 475/41 and trail = G_z - CP_z = 550/41.
TEST(KinematicsDesign, ScrubAndTrail) {
  const kingpin::Vec3<double>& cp = s.c.contact_point;
  CHECK(geometries::distance(cp, {0.0, 0.0, 0.0}) <= 1e-12);
  const double t = (cp.y - 115.0) / 205.0;
  DOUBLES_EQUAL(cp.x - (-20.0 - 15.0 * t), s.c.scrub_mm, 1e-12);
  DOUBLES_EQUAL((5.0 - 15.0 * t) - cp.z, s.c.trail_mm, 1e-12);
  DOUBLES_EQUAL(475.0 / 41.0, s.c.scrub_mm, 1e-9);
  DOUBLES_EQUAL(550.0 / 41.0, s.c.trail_mm, 1e-9);
}

// Upper axis (front - rear) = (0, 10, 220): Uy = atan2(10, 220), Uz = 0.
// Foot of UBJ on it: UBJ - rear = (295, 40, 110), t = (10*40 + 220*110)/48500
// = 246/485, so the arm is (295, 40 - 2460/485, .) and Ux = atan2(16940/485, 295).
// Lower axis (0, -5, 250): Ly = atan2(-5, 250), Lz = 0.
TEST(KinematicsDesign, ArmAngles) {
  DOUBLES_EQUAL(std::atan2(10.0, 220.0) * kDeg, s.c.upper.pitch_deg, 1e-12);
  DOUBLES_EQUAL(0.0, s.c.upper.yaw_deg, 1e-12);
  DOUBLES_EQUAL(std::atan2(16940.0 / 485.0, 295.0) * kDeg, s.c.upper.swing_deg, 1e-12);
  DOUBLES_EQUAL(std::atan2(-5.0, 250.0) * kDeg, s.c.lower.pitch_deg, 1e-12);
  DOUBLES_EQUAL(0.0, s.c.lower.yaw_deg, 1e-12);
}
