// The 9 x 9 solver's building blocks on small hand-worked systems:
// Gaussian elimination, and body coefficients in the basis (u, v, u x v).
#include <cmath>

#include "common/math_double.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/body_frame.hpp"
#include "kinematics/linear_solve.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::Rng;
using kingpin::BodyCoefficients;
using kingpin::Vec3;
using kingpin::fixed::Fixed;

namespace {

// Textbook Gaussian elimination with partial pivoting, every product
// formed (no skipped zeros, no stored factors): what solve_linear() must
// reproduce to the bit.
template <typename T, size_t N>
bool reference_solve(T (&a)[N][N], T (&b)[N], T (&x)[N]) {
  constexpr int n = static_cast<int>(N);
  using M = kingpin::Math<T>;
  T inverse_pivot[N] = {};
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (M::abs(a[r][col]) > M::abs(a[pivot][col])) pivot = r;
    if (!(M::abs(a[pivot][col]) > M::singular_pivot())) return false;
    for (int c = 0; c < n; ++c) {
      const T t = a[col][c];
      a[col][c] = a[pivot][c];
      a[pivot][c] = t;
    }
    const T t = b[col];
    b[col] = b[pivot];
    b[pivot] = t;
    inverse_pivot[col] = M::from_int(1) / a[col][col];
    for (int r = col + 1; r < n; ++r) {
      const T f = a[r][col] * inverse_pivot[col];
      for (int c = col; c < n; ++c) a[r][c] = a[r][c] - f * a[col][c];
      b[r] = b[r] - f * b[col];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    T s = b[r];
    for (int c = r + 1; c < n; ++c) s = s - a[r][c] * x[c];
    x[r] = s * inverse_pivot[r];
  }
  return true;
}

// A random 9 x 9 system shaped like the kinematic Jacobian: about half the
// entries exactly zero, the rest of order one, the right-hand side in mm.
template <typename T>
void random_system(Rng& rng, T (&a)[9][9], T (&b)[9], T (*convert)(double)) {
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 9; ++c)
      a[r][c] = rng.next() % 2 == 0 ? convert(0.0) : convert(rng.uniform(-1.0, 1.0));
    b[r] = convert(rng.uniform(-5.0, 5.0));
  }
}

Fixed fixed_of(double v) { return Fixed::from_raw(static_cast<int64_t>(llround(v * 16777216.0))); }
double double_of(double v) { return v; }

template <typename T>
void check_same_as_reference(T (*convert)(double), uint64_t seed) {
  Rng rng(seed);
  int solved = 0;
  const int n = fixed_helpers::samples(2000);
  for (int i = 0; i < n; ++i) {
    T a[9][9], b[9], x[9] = {};
    random_system(rng, a, b, convert);
    T ra[9][9], rb[9], rx[9] = {};
    for (int r = 0; r < 9; ++r) {
      for (int c = 0; c < 9; ++c) ra[r][c] = a[r][c];
      rb[r] = b[r];
    }
    const bool ok = kingpin::solve_linear(a, b, x);
    CHECK_EQUAL(reference_solve(ra, rb, rx), ok);
    if (!ok) continue;
    ++solved;
    for (int r = 0; r < 9; ++r) CHECK(x[r] == rx[r]);
  }
  CHECK(solved > n / 2);  // the comparison was not vacuous
}

}  // namespace

TEST_GROUP(KinematicsLinearSolve){};

// 2x + y - z = 8, -3x - y + 2z = -11, -2x + y + 2z = -3  =>  (2, 3, -1).
TEST(KinematicsLinearSolve, ThreeByThree) {
  double a[3][3] = {{2, 1, -1}, {-3, -1, 2}, {-2, 1, 2}};
  double b[3] = {8, -11, -3};
  double x[3] = {};
  CHECK(kingpin::solve_linear(a, b, x));
  DOUBLES_EQUAL(2.0, x[0], 1e-14);
  DOUBLES_EQUAL(3.0, x[1], 1e-14);
  DOUBLES_EQUAL(-1.0, x[2], 1e-14);
}

// A zero leading entry needs a row swap: y = 2, x + y = 5  =>  (3, 2).
TEST(KinematicsLinearSolve, PivotsPastAZero) {
  double a[2][2] = {{0, 1}, {1, 1}};
  double b[2] = {2, 5};
  double x[2] = {};
  CHECK(kingpin::solve_linear(a, b, x));
  DOUBLES_EQUAL(3.0, x[0], 1e-15);
  DOUBLES_EQUAL(2.0, x[1], 1e-15);
}

// Without pivoting 1e-20 would be the pivot and x would be lost:
// 1e-20 x + y = 1, x + y = 2  =>  x = 1, y = 1 (to double precision).
TEST(KinematicsLinearSolve, PartialPivotingKeepsAccuracy) {
  double a[2][2] = {{1e-20, 1}, {1, 1}};
  double b[2] = {1, 2};
  double x[2] = {};
  CHECK(kingpin::solve_linear(a, b, x));
  DOUBLES_EQUAL(1.0, x[0], 1e-15);
  DOUBLES_EQUAL(1.0, x[1], 1e-15);
}

// Skipping exact zeros and storing the factors changes no result: bit for
// bit the textbook elimination, in fixed point and in double.
TEST(KinematicsLinearSolve, SameResultsAsTextbookEliminationFixed) {
  check_same_as_reference<Fixed>(fixed_of, 0x501BE001);
}

TEST(KinematicsLinearSolve, SameResultsAsTextbookEliminationDouble) {
  check_same_as_reference<double>(double_of, 0x501BE002);
}

// One factorisation, several right-hand sides: each solve is the fresh
// solve's answer, and solves the system (checked in long double).
TEST(KinematicsLinearSolve, OneFactorisationManyRightHandSides) {
  Rng rng(0x501BE003);
  for (int i = 0; i < 50; ++i) {
    Fixed a[9][9], b[9];
    random_system(rng, a, b, fixed_of);
    kingpin::LuFactors<Fixed, 9> f = {};
    for (int r = 0; r < 9; ++r)
      for (int c = 0; c < 9; ++c) f.lu[r][c] = a[r][c];
    if (!kingpin::lu_factor(f)) continue;
    for (int k = 0; k < 3; ++k) {
      Fixed rhs[9], x[9] = {}, fresh_rhs[9], fresh_x[9] = {};
      for (int r = 0; r < 9; ++r) rhs[r] = fresh_rhs[r] = fixed_of(rng.uniform(-5.0, 5.0));
      Fixed copy[9][9];
      for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 9; ++c) copy[r][c] = a[r][c];
      const Fixed original[9] = {rhs[0], rhs[1], rhs[2], rhs[3], rhs[4],
                                 rhs[5], rhs[6], rhs[7], rhs[8]};
      kingpin::lu_solve(f, rhs, x);
      CHECK(kingpin::solve_linear(copy, fresh_rhs, fresh_x));
      for (int r = 0; r < 9; ++r) CHECK(x[r] == fresh_x[r]);
      // Well-conditioned systems only: |x| moderate, so the residual
      // measures the solve and not the matrix.
      long double worst_x = 0;
      for (const Fixed& v : x) worst_x = fmaxl(worst_x, fabsl(fixed_helpers::value_of(v.raw())));
      if (worst_x > 100) continue;
      for (int r = 0; r < 9; ++r) {
        long double s = 0;
        for (int c = 0; c < 9; ++c)
          s += fixed_helpers::value_of(a[r][c].raw()) * fixed_helpers::value_of(x[c].raw());
        CHECK(fabsl(s - fixed_helpers::value_of(original[r].raw())) < 1e-4L);
      }
    }
  }
}

TEST(KinematicsLinearSolve, SingularIsRefused) {
  double a[3][3] = {{1, 2, 3}, {2, 4, 6}, {0, 1, 1}};  // row 2 = 2 * row 1
  double b[3] = {1, 2, 3};
  double x[3] = {};
  CHECK_FALSE(kingpin::solve_linear(a, b, x));
  double z[2][2] = {{0, 0}, {0, 0}};
  double c[2] = {0, 0};
  double y[2] = {};
  CHECK_FALSE(kingpin::solve_linear(z, c, y));
}

// u = (2, 0, 0), v = (1, 1, 0). The basis is u' = u/|u| = (1, 0, 0),
// v' = v/|v| = (1, 1, 0)/r2, w' = u' x v' = (0, 0, 1)/r2, r2 = sqrt 2.
// (3, 1, 4) = a u' + b v' + c w':  b/r2 = 1 (y) => b = r2;  a + b/r2 = 3 (x)
// => a = 2;  c/r2 = 4 (z) => c = 4 r2.
TEST(KinematicsLinearSolve, BodyCoefficientsByHand) {
  const double r2 = std::sqrt(2.0);
  BodyCoefficients<double> c{};
  CHECK(kingpin::body_coefficients<double>({2, 0, 0}, {1, 1, 0}, {3, 1, 4}, 0.0, c));
  DOUBLES_EQUAL(0.5, c.scale_u, 1e-15);
  DOUBLES_EQUAL(1.0 / r2, c.scale_v, 1e-15);
  DOUBLES_EQUAL(2.0, c.along_u, 1e-14);
  DOUBLES_EQUAL(r2, c.along_v, 1e-14);
  DOUBLES_EQUAL(4.0 * r2, c.along_w, 1e-14);
}

// Turn the basis a quarter about Z, (x, y, z) -> (-y, x, z): the same
// coefficients rebuild the turned point, (3, 1, 4) -> (-1, 3, 4).
TEST(KinematicsLinearSolve, BodyPointFollowsARotation) {
  BodyCoefficients<double> c{};
  CHECK(kingpin::body_coefficients<double>({2, 0, 0}, {1, 1, 0}, {3, 1, 4}, 0.0, c));
  const Vec3<double> p = kingpin::body_point<double>(c, {0, 2, 0}, {-1, 1, 0});
  DOUBLES_EQUAL(-1.0, p.x, 1e-15);
  DOUBLES_EQUAL(3.0, p.y, 1e-15);
  DOUBLES_EQUAL(4.0, p.z, 1e-15);
}

TEST(KinematicsLinearSolve, ParallelBasisIsRefused) {
  BodyCoefficients<double> c{};
  CHECK_FALSE(kingpin::body_coefficients<double>({1, 2, 3}, {2, 4, 6}, {1, 0, 0}, 0.0, c));
  // And a nearly parallel one, below the requested |u x v|^2.
  CHECK_FALSE(kingpin::body_coefficients<double>({1, 0, 0}, {1, 1e-3, 0}, {1, 0, 0}, 1e-5, c));
}

// The wheel-centre height and its row of the Jacobian: body_point_height()
// against body_point().y, body_point_height_gradient() against
// body_point_change() along each unit direction (to the bit, in both
// number types) and against a central difference of body_point().
TEST(KinematicsLinearSolve, BodyPointHeightGradient) {
  Rng rng(0x501BE004);
  for (int i = 0; i < 200; ++i) {
    auto random_vec = [&](double lo, double hi) {
      return Vec3<double>{rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
    };
    const Vec3<double> u = random_vec(-300.0, 300.0), v = random_vec(-300.0, 300.0);
    const Vec3<double> offset = random_vec(-200.0, 200.0);
    BodyCoefficients<double> c{};
    if (!kingpin::body_coefficients(
            u, v, offset, 0.01, c,
            i % 2 == 0 ? kingpin::BodyScale::length : kingpin::BodyScale::unit))
      continue;
    const Vec3<double> none = {0, 0, 0};
    const Vec3<double> axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    CHECK(kingpin::body_point_height(c, u, v) == kingpin::body_point(c, u, v).y);
    Vec3<double> du{}, dv{};
    kingpin::body_point_height_gradient(c, u, v, du, dv);
    const double gu[3] = {du.x, du.y, du.z}, gv[3] = {dv.x, dv.y, dv.z};
    const double h = 1e-3;
    for (int a = 0; a < 3; ++a) {
      CHECK(gu[a] == kingpin::body_point_change(c, u, v, axes[a], none).y);
      CHECK(gv[a] == kingpin::body_point_change(c, u, v, none, axes[a]).y);
      auto moved = [&](const Vec3<double>& d) { return Vec3<double>{d.x * h, d.y * h, d.z * h}; };
      const double fu = (kingpin::body_point(c, u + moved(axes[a]), v).y -
                         kingpin::body_point(c, u - moved(axes[a]), v).y) /
                        (2 * h);
      const double fv = (kingpin::body_point(c, u, v + moved(axes[a])).y -
                         kingpin::body_point(c, u, v - moved(axes[a])).y) /
                        (2 * h);
      DOUBLES_EQUAL(fu, gu[a], 1e-7 * (1 + fabs(fu)));
      DOUBLES_EQUAL(fv, gv[a], 1e-7 * (1 + fabs(fv)));
    }
    // The same in fixed point, to the bit.
    auto fx = [](const Vec3<double>& p) {
      return Vec3<Fixed>{fixed_of(p.x), fixed_of(p.y), fixed_of(p.z)};
    };
    const BodyCoefficients<Fixed> cf = {fixed_of(c.scale_u), fixed_of(c.scale_v),
                                        fixed_of(c.scale_w), fixed_of(c.along_u),
                                        fixed_of(c.along_v), fixed_of(c.along_w)};
    const Vec3<Fixed> uf = fx(u), vf = fx(v), nf = fx(none);
    CHECK(kingpin::body_point_height(cf, uf, vf) == kingpin::body_point(cf, uf, vf).y);
    Vec3<Fixed> duf{}, dvf{};
    kingpin::body_point_height_gradient(cf, uf, vf, duf, dvf);
    const Fixed guf[3] = {duf.x, duf.y, duf.z}, gvf[3] = {dvf.x, dvf.y, dvf.z};
    for (int a = 0; a < 3; ++a) {
      CHECK(guf[a] == kingpin::body_point_change(cf, uf, vf, fx(axes[a]), nf).y);
      CHECK(gvf[a] == kingpin::body_point_change(cf, uf, vf, nf, fx(axes[a])).y);
    }
  }
}
