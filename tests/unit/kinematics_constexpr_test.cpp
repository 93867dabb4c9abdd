// What `constexpr` on the kinematics templates promises (number_traits.hpp):
// that they can be evaluated at compile time for the core's Fixed, whose
// Math<Fixed> is constexpr but for sqrt and the trigonometry. Here they
// are, in static_asserts, on a made-up linkage of round numbers. (Not for
// double: host/common/math_double.hpp's Math<double> is not constexpr.)
// The templates that take a square root or an angle on every path for
// every number type (the alignment, the characteristics, their rates,
// the contact point, the damper's length) are `inline`, not `constexpr`.
#include "fixed/fixed_math.hpp"
#include "kinematics/alignment_rate.hpp"
#include "kinematics/body_frame.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/linear_solve.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/pose_rates.hpp"
#include "kinematics/solver.hpp"
#include "kinematics/travel_rate.hpp"
#include "kinematics/vec3.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using kingpin::Linkage;
using kingpin::Pose;
using kingpin::SolveStatus;
using kingpin::Target;
using kingpin::Vec3;
using kingpin::fixed::Fixed;

constexpr Fixed f(int n) { return Fixed::from_int(n); }
constexpr Vec3<Fixed> v(int x, int y, int z) { return {f(x), f(y), f(z)}; }
constexpr bool same(const Vec3<Fixed>& a, const Vec3<Fixed>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

// Vectors.
static_assert(same(v(1, 2, 3) + v(4, 5, 6), v(5, 7, 9)));
static_assert(same(v(4, 5, 6) - v(1, 2, 3), v(3, 3, 3)));
static_assert(same(f(2) * v(1, 2, 3), v(2, 4, 6)));
static_assert(kingpin::dot(v(1, 2, 3), v(4, 5, 6)) == f(32));
static_assert(same(kingpin::cross(v(1, 0, 0), v(0, 1, 0)), v(0, 0, 1)));
static_assert(kingpin::norm2(v(2, 3, 6)) == f(49));

// A short-long-arm corner made of 3-4-5 triangles, every link length a
// whole number of mm: UBJ (0, 300, 0) on an upper arm pivoting about z at
// x = -300, LBJ at the origin on a lower one below it (both arms 500 mm to
// each pivot), the tie-rod outer at (0, 0, 400), its inner (-300, 0, 400);
// the wheel centre half way up the upright. At design it solves travel 0.
using kingpin::PointId;

constexpr Linkage<Fixed> made_up_linkage() {
  Linkage<Fixed> k = {};
  kingpin::Hardpoints<Fixed>& h = k.geometry.points;
  h.at(PointId::upper_front) = v(-300, 300, 400);
  h.at(PointId::upper_rear) = v(-300, 300, -400);
  h.at(PointId::upper_ball_joint) = v(0, 300, 0);
  h.at(PointId::lower_front) = v(-300, 0, 400);
  h.at(PointId::lower_rear) = v(-300, 0, -400);
  h.at(PointId::lower_ball_joint) = v(0, 0, 0);
  h.at(PointId::tie_rod_inner) = v(-300, 0, 400);
  h.at(PointId::tie_rod_outer) = v(0, 0, 400);
  h.at(PointId::wheel_centre) = v(0, 150, 0);
  k.geometry.rack_axis = v(1, 0, 0);
  const int lengths[kingpin::kDistanceResiduals] = {500, 500, 500, 500, 300, 500, 400, 300};
  for (int i = 0; i < kingpin::kDistanceResiduals; ++i) {
    k.length[i] = f(lengths[i]);
    k.length_sq[i] = f(lengths[i] * lengths[i]);
    k.inv_length[i] = Fixed::from_ratio(1, lengths[i]);
  }
  // WC = LBJ + (UBJ - LBJ) / 2.
  k.wheel_centre = {f(1), f(1), Fixed(), Fixed::from_ratio(1, 2), Fixed(), Fixed()};
  k.spin_axis = {f(1), f(1), Fixed(), Fixed(), Fixed(), Fixed()};
  return k;
}

constexpr Linkage<Fixed> kLinkage = made_up_linkage();
constexpr Pose<Fixed> kDesign = kingpin::design_pose(kLinkage);

constexpr Fixed worst_residual(const Pose<Fixed>& p, const Target<Fixed>& t) {
  Fixed r[kingpin::kUnknowns] = {};
  kingpin::residuals(kLinkage, p, t, r);
  return kingpin::detail::max_abs(r);
}

// The design pose solves travel 0; 1 mm up it does not.
static_assert(worst_residual(kDesign, {Fixed(), Fixed()}) == Fixed());
static_assert(worst_residual(kDesign, {f(1), Fixed()}) == f(1));
static_assert(same(kingpin::wheel_centre_of(kLinkage, kDesign), v(0, 150, 0)));

// Newton's method, both kinds, and the march: from the design pose to
// travel 4 mm, each converged, and to the same wheel centre height.
struct Solved {
  int iterations;
  SolveStatus status;
  Fixed wheel_centre_y;
};

template <bool kChord>
constexpr Solved solve_to(Fixed travel) {
  Pose<Fixed> p = kDesign;
  Solved s = {0, SolveStatus::ok, Fixed()};
  s.iterations = kChord ? kingpin::chord_newton(kLinkage, p, {travel, Fixed()}, s.status)
                        : kingpin::newton(kLinkage, p, {travel, Fixed()}, s.status);
  s.wheel_centre_y = kingpin::wheel_centre_of(kLinkage, p).y;
  return s;
}

constexpr Fixed kTolerance = kingpin::Math<Fixed>::newton_tolerance();
constexpr Solved kNewton = solve_to<false>(f(4));
constexpr Solved kChordNewton = solve_to<true>(f(4));
static_assert(kNewton.status == SolveStatus::ok && kNewton.iterations > 0);
static_assert(kChordNewton.status == SolveStatus::ok && kChordNewton.iterations > 0);
static_assert(kingpin::Math<Fixed>::abs(kNewton.wheel_centre_y - f(154)) <= kTolerance);
static_assert(kingpin::Math<Fixed>::abs(kChordNewton.wheel_centre_y - f(154)) <= kTolerance);

constexpr kingpin::SolveReport<Fixed> march_to(Fixed travel) {
  Pose<Fixed> p = kDesign;
  return kingpin::march(kLinkage, p, {Fixed(), Fixed()}, {travel, Fixed()});
}
static_assert(march_to(f(5)).status == SolveStatus::ok && march_to(f(5)).substeps == 3);

// The pose's rates at design: parallel arms, so UBJ and LBJ rise 1 mm per
// mm of wheel-centre travel; and the wheel centre's own rate with them.
constexpr Pose<Fixed> rates_at_design() {
  Pose<Fixed> rate = {};
  Pose<Fixed> per_rack = {};
  if (!kingpin::pose_rates(kLinkage, kDesign, Fixed(), rate, &per_rack)) return {};
  return rate;
}
constexpr bool near(const Vec3<Fixed>& a, const Vec3<Fixed>& b) {
  const Fixed e = Fixed::from_raw(64);
  return kingpin::Math<Fixed>::abs(a.x - b.x) <= e && kingpin::Math<Fixed>::abs(a.y - b.y) <= e &&
         kingpin::Math<Fixed>::abs(a.z - b.z) <= e;
}
static_assert(near(rates_at_design().ubj, v(0, 1, 0)));
static_assert(near(rates_at_design().lbj, v(0, 1, 0)));

constexpr Vec3<Fixed> wheel_centre_rate() {
  Vec3<Fixed> d_wc = {};
  Vec3<Fixed> d_spin = {};
  if (!kingpin::wheel_rates(kLinkage, kDesign, Fixed(), d_wc, d_spin)) return {};
  return d_wc;
}
static_assert(near(wheel_centre_rate(), v(0, 1, 0)));

// A linear system, and a singular one refused.
constexpr bool solves_linear() {
  const Fixed a[2][2] = {{f(2), f(1)}, {f(1), f(3)}};
  Fixed b[2] = {f(3), f(5)};
  Fixed x[2] = {};
  return kingpin::solve_linear(a, b, x) &&
         near({x[0], x[1], Fixed()}, {Fixed::from_ratio(4, 5), Fixed::from_ratio(7, 5), Fixed()});
}
static_assert(solves_linear());
constexpr bool refuses_singular() {
  const Fixed a[2][2] = {{f(1), f(2)}, {f(2), f(4)}};
  Fixed b[2] = {f(1), f(1)};
  Fixed x[2] = {};
  return !kingpin::solve_linear(a, b, x);
}
static_assert(refuses_singular());

// The rest of what stays constexpr: the rate of an angle, a line's
// direction, the damper's moving end (on the lower arm, at its ball
// joint's offset), the sub-step count.
static_assert(kingpin::detail::atan2_rate(f(1), f(1), f(1), Fixed()) == Fixed::from_ratio(1, 2));
static_assert(kingpin::detail::line_direction<Fixed>({f(1), f(2), f(3)}).b == f(-1));
static_assert(kingpin::detail::substeps_for<Fixed>({Fixed(), Fixed()}, {f(9), f(1)}) == 5);
static_assert(kingpin::Half<Fixed>::of(f(3)) == Fixed::from_ratio(3, 2));
constexpr Vec3<Fixed> damper_end() {
  Linkage<Fixed> k =
      kLinkage;  // the arm point at the lower ball joint: LBJ - front in the arm's basis
  k.damper_arm = {f(1), f(1), Fixed(), Fixed(), f(1), Fixed()};
  return kingpin::damper_arm_point(k, kDesign);
}
static_assert(same(damper_end(), v(0, 0, 0)));

}  // namespace

// The static_asserts above are the test; this runs one of them again at
// run time, so that the file shows in the test list.
TEST_GROUP(KinematicsConstexpr){};

TEST(KinematicsConstexpr, NewtonAtRunTimeAgreesWithCompileTime) {
  const Solved s = solve_to<false>(f(4));
  CHECK(s.status == kNewton.status);
  LONGS_EQUAL(kNewton.iterations, s.iterations);
  CHECK(s.wheel_centre_y == kNewton.wheel_centre_y);
}
