// An axle's roll centre, Ackermann and anti-geometry against hand-worked
// linkages: a parallelogram axle (its roll centre on the ground), a steering
// linkage derived to be 100 % Ackermann at one lock, and wishbones whose
// side-view instant centres are known in closed form.
#include <cmath>
#include <string>

#include "support/test_geometries.hpp"
#include "support/vehicle_cars.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::CornerGeometry;
using kingpin::Vec3;
using kingpin::host::Car;
using kingpin::host::VehicleRecord;
using kingpin::host::VehicleRequest;
using vehicle_cars::at;

namespace {

constexpr double kRad = M_PI / 180.0;

vehicle_text::Axle axle_of(const CornerGeometry<double>& g, double x, bool rack) {
  vehicle_text::Axle a;
  a.left = g;
  a.x = x;
  a.half_track = 600.0;
  a.rack = rack;
  return a;
}

// The front steered (a [front.rack]) or not; the rear 1600 mm behind.
Car car_of(const CornerGeometry<double>& front, bool steered, const CornerGeometry<double>& rear,
           const std::string& data = vehicle_cars::kVehicleData) {
  const vehicle_text::Axle f = axle_of(front, 0.0, steered);
  const vehicle_text::Axle r = axle_of(rear, -1600.0, false);
  return vehicle_cars::parse(vehicle_text::vehicle_toml(f, &r, data));
}

}  // namespace

TEST_GROUP(VehicleAxle){};

// Parallel, equal arms (support/test_geometries.hpp): both sides' lines run
// from the contact patches parallel to the arms. At rest they are the
// ground itself: the roll centre is on the ground (on the centre plane).
// In heave the arms turn by asin(travel / 280) and the lines meet on the
// centre plane at the corner's own rc_y (a closed form, checked there).
TEST(VehicleAxle, ParallelogramAxleRollCentreIsOnTheGround) {
  const CornerGeometry<double> g = geometries::parallelogram();
  const Car car = car_of(g, false, g);
  VehicleRequest q;
  q.heave = kingpin::host::Range{0.0, 30.0};
  q.steps = 3;
  const std::vector<VehicleRecord> rows = vehicle_cars::run(car, q);
  DOUBLES_EQUAL(0.0, *at(rows[0], "front_rc_height_mm"), 0.0);
  DOUBLES_EQUAL(0.0, *at(rows[0], "front_rc_lateral_mm"), 0.0);
  DOUBLES_EQUAL(0.0, *at(rows[0], "rear_rc_height_mm"), 0.0);
  for (const VehicleRecord& r : rows) {
    const double travel = *at(r, "heave_mm");
    const double run = std::sqrt(280.0 * 280.0 - travel * travel);
    DOUBLES_EQUAL(travel / run * (-600.0 - (run - 280.0)), *at(r, "front_rc_height_mm"), 1e-9);
    DOUBLES_EQUAL(0.0, *at(r, "front_rc_lateral_mm"), 1e-9);
  }
}

// A steering linkage built to be exactly Ackermann at one lock. Vertical
// steering axes through the contact patches (no scrub, no caster, no
// camber): each wheel turns about its contact patch, which stays put, so
// the ideal is the plain cot(d_o) - cot(d_i) = track / wheelbase. The
// tie-rod outer joint (-50, 150, -100) turns with the wheel about the axis;
// for a left turn with the inner (left) wheel at 20 deg the outer one must
// be at acot(cot 20 deg + 1200 / 1600). The left corner sees rack r0 and the
// right (mirrored) corner -r0, so the left corner alone must reach 20 deg at
// rack r0 and -d_o at -r0: a tie-rod inner point Q with
//   |TRO(0) - Q| = |TRO(20) - (Q + r0 X)| = |TRO(-d_o) - (Q - r0 X)|,
// two equations linear in Q's x and z (the squares cancel). r0 = -30 mm
// puts Q inboard behind the axle, an ordinary rear-mounted rack.
TEST(VehicleAxle, AckermannOfAHandBuiltLinkage) {
  const double inner = 20.0 * kRad;
  const double outer = std::atan(1.0 / (1.0 / std::tan(inner) + 1200.0 / 1600.0));
  const double x0 = -50.0, z0 = -100.0, r0 = -30.0;
  auto tro = [&](double d) {
    return Vec3<double>{x0 * std::cos(d) + z0 * std::sin(d), 150.0,
                        -x0 * std::sin(d) + z0 * std::cos(d)};
  };
  const Vec3<double> p0 = tro(0.0), pi = tro(inner), po = tro(-outer);
  // 2 (a - b) u + 2 (c - d) w = a^2 - b^2 + c^2 - d^2, for both turned positions.
  const double a1 = pi.x - r0, c1 = pi.z, a2 = po.x + r0, c2 = po.z, b = p0.x, d = p0.z;
  const double m11 = 2 * (a1 - b), m12 = 2 * (c1 - d), m21 = 2 * (a2 - b), m22 = 2 * (c2 - d);
  const double k1 = a1 * a1 - b * b + c1 * c1 - d * d, k2 = a2 * a2 - b * b + c2 * c2 - d * d;
  const double det = m11 * m22 - m12 * m21;
  const Vec3<double> q = {(k1 * m22 - m12 * k2) / det, 150.0, (m11 * k2 - k1 * m21) / det};
  CHECK(q.x < -150.0);

  CornerGeometry<double> g = geometries::parallelogram();
  g.points.at(kingpin::PointId::upper_front) = {-300, 350, 100};
  g.points.at(kingpin::PointId::upper_rear) = {-300, 350, -100};
  g.points.at(kingpin::PointId::upper_ball_joint) = {0, 350, 0};
  g.points.at(kingpin::PointId::lower_front) = {-300, 100, 100};
  g.points.at(kingpin::PointId::lower_rear) = {-300, 100, -100};
  g.points.at(kingpin::PointId::lower_ball_joint) = {0, 100, 0};
  g.points.at(kingpin::PointId::tie_rod_outer) = p0;
  g.points.at(kingpin::PointId::tie_rod_inner) = q;
  g.rack_axis = {1.0, 0.0, 0.0};
  const Car car = car_of(g, true, g);
  DOUBLES_EQUAL(1600.0, car.wheelbase(), 0.0);
  DOUBLES_EQUAL(1200.0, car.track(kingpin::host::Axle::front), 0.0);
  VehicleRequest turn;
  turn.rack = kingpin::host::Range{r0, -r0};  // left turn, straight, right turn
  turn.steps = 2;
  const std::vector<VehicleRecord> rows = vehicle_cars::run(car, turn);
  DOUBLES_EQUAL(20.0, *at(rows[0], "fl_steer_deg"), 1e-9);
  DOUBLES_EQUAL(outer / kRad, -*at(rows[0], "fr_steer_deg"), 1e-9);
  DOUBLES_EQUAL(100.0, *at(rows[0], "front_ackermann_pct"), 1e-6);
  CHECK(!at(rows[1], "front_ackermann_pct").has_value());           // straight ahead: undefined
  DOUBLES_EQUAL(100.0, *at(rows[2], "front_ackermann_pct"), 1e-6);  // the mirror image
  // Halfway to that lock the linkage is near, not at, the ideal.
  VehicleRequest half;
  half.rack = kingpin::host::Range{r0 / 2, r0 / 2};
  half.steps = 1;
  const double pct = *at(vehicle_cars::run(car, half)[0], "front_ackermann_pct");
  CHECK(std::fabs(pct - 100.0) > 1e-3 && std::fabs(pct - 100.0) < 20.0);
}

// Wishbones whose points each lie on a plane y = y0 + k z (whatever x):
// their side-view lines are those planes, so the side-view instant centre
// is where 300 + 0.05 z = 100 - 0.05 z: z = -2000 (behind the front wheel),
// y = 200. Mirrored fore and aft for the rear (z = +2000). Then, with a
// 1600 mm wheelbase and the CG 400 mm up (L / h = 4):
//   front anti-dive, outboard brakes (from the contact patch): tan = 200 / 2000
//     100 * 0.6 * 0.1 * 4 = 24 %
//   rear anti-lift, inboard brakes (from the wheel centre, 228 high):
//     tan = (200 - 228) / 2000; 100 * 0.4 * -0.014 * 4 = -2.24 %
//   front anti-lift, inboard drive: 100 * 0.3 * -0.014 * 4 = -1.68 %
//   rear anti-squat, outboard drive (hub motors): 100 * 0.7 * 0.1 * 4 = 28 %
TEST(VehicleAxle, AntiGeometryFromKnownSideViewCentres) {
  auto corner = [](double k) {  // k: the upper plane's slope; the lower's is -k
    CornerGeometry<double> g = geometries::parallelogram();
    g.points.at(kingpin::PointId::upper_front) = {-300, 300 + k * 100, 100};
    g.points.at(kingpin::PointId::upper_rear) = {-300, 300 - k * 100, -100};
    g.points.at(kingpin::PointId::upper_ball_joint) = {-20, 300, 0};
    g.points.at(kingpin::PointId::lower_front) = {-300, 100 - k * 100, 100};
    g.points.at(kingpin::PointId::lower_rear) = {-300, 100 + k * 100, -100};
    g.points.at(kingpin::PointId::lower_ball_joint) = {-20, 100, 0};
    return g;
  };
  const Car car =
      car_of(corner(0.05), false, corner(-0.05),
             "cg_height = 400.0\ncg_from_front = 800.0\nfront_brake_share = 0.6\n"
             "front_drive_share = 0.3\nrear_brakes = \"inboard\"\nfront_drive = \"inboard\"\n"
             "rear_drive = \"outboard\"\n");
  VehicleRequest q;
  q.heave = kingpin::host::Range{0.0, 0.0};
  q.steps = 1;
  const VehicleRecord r = vehicle_cars::run(car, q)[0];
  DOUBLES_EQUAL(-2000.0, *at(r, "fl_svic_z"), 1e-9);
  DOUBLES_EQUAL(200.0, *at(r, "fl_svic_y"), 1e-9);
  DOUBLES_EQUAL(24.0, *at(r, "front_anti_dive_pct"), 1e-9);
  DOUBLES_EQUAL(-2.24, *at(r, "rear_anti_lift_pct"), 1e-9);
  DOUBLES_EQUAL(-1.68, *at(r, "front_anti_lift_pct"), 1e-9);
  DOUBLES_EQUAL(28.0, *at(r, "rear_anti_squat_pct"), 1e-9);
}

// Arms parallel in side view (both planes y = y0 - 0.1 z, rising toward the
// rear): no instant centre, the swing arm is infinitely long and its line
// runs parallel to the arms at tan = 0.1, from either reference point.
// Front anti-dive 100 * 0.65 * 0.1 * 1600 / 300.
TEST(VehicleAxle, AntiGeometryOfParallelSideViewArms) {
  CornerGeometry<double> g = geometries::parallelogram();
  g.points.at(kingpin::PointId::upper_front) = {-300, 290, 100};
  g.points.at(kingpin::PointId::upper_rear) = {-300, 310, -100};
  g.points.at(kingpin::PointId::lower_front) = {-300, 90, 100};
  g.points.at(kingpin::PointId::lower_rear) = {-300, 110, -100};
  g.points.at(kingpin::PointId::upper_ball_joint) = {-20, 300, 0};
  g.points.at(kingpin::PointId::lower_ball_joint) = {-20, 100, 0};
  const Car car = car_of(g, false, geometries::parallelogram(),
                         "cg_height = 300.0\ncg_from_front = 800.0\nfront_brake_share = 0.65\n"
                         "front_drive_share = 0.0\nfront_brakes = \"inboard\"\n");
  VehicleRequest q;
  q.heave = kingpin::host::Range{0.0, 0.0};
  q.steps = 1;
  const VehicleRecord r = vehicle_cars::run(car, q)[0];
  CHECK(!at(r, "fl_svic_z").has_value());
  DOUBLES_EQUAL(100.0 * 0.65 * 0.1 * 1600.0 / 300.0, *at(r, "front_anti_dive_pct"), 1e-9);
  CHECK(!at(r, "front_anti_lift_pct").has_value());  // no front drive
}
