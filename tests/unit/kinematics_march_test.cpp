// The marching solver: the pose does not depend on how the path is cut into
// calls, and a target out of reach fails cleanly at the linkage's limit.
#include <cmath>

#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "support/exact_oracle.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::Pose;
using kingpin::SolveReport;
using kingpin::SolveStatus;
using kingpin::Target;

namespace {

double pose_gap(const Pose<double>& a, const Pose<double>& b) {
  const double u = geometries::distance(a.ubj, b.ubj);
  const double l = geometries::distance(a.lbj, b.lbj);
  const double t = geometries::distance(a.tro, b.tro);
  return std::fmax(u, std::fmax(l, t));
}

void check_report(const SolveReport<double>& r) {
  CHECK(r.status == SolveStatus::ok);
  CHECK(r.iterations > 0);
  CHECK(r.iterations <= kingpin::kMaxNewtonIterations * r.substeps);
}

// Far past the bump (droop) limit: the march stops with a failure status at
// a travel the oracle can still reach, within one sub-step of the limit.
// Marching on from there in 0.01 mm steps ends where the oracle's reach does.
void check_unreachable(const kingpin::Linkage<double>& k, const kingpin::CornerGeometry<double>& g,
                       double far) {
  const oracle::ExactOracle o(g);
  Pose<double> pose = kingpin::design_pose(k);
  const SolveReport<double> r =
      kingpin::march(k, pose, Target<double>{0.0, 0.0}, Target<double>{far, 0.0});
  CHECK(r.status != SolveStatus::ok);
  const double substep = std::fabs(far) / kingpin::kMaxSubsteps;
  const double dir = far > 0.0 ? 1.0 : -1.0;
  const oracle::Solution at = o.solve(r.reached.travel, 0.0);
  CHECK(at.solved);
  CHECK(geometries::distance(at.pose.ubj, pose.ubj) <= 1e-4);
  CHECK_FALSE(o.solve(r.reached.travel + dir * substep, 0.0).solved);
  // The oracle's reach, by bisection on solvability.
  double in = r.reached.travel;
  double out = r.reached.travel + dir * substep;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (in + out);
    if (o.solve(mid, 0.0).solved) {
      in = mid;
    } else {
      out = mid;
    }
  }
  Target<double> t = r.reached;
  for (int i = 0; i < 1000; ++i) {
    const Target<double> next = {t.travel + dir * 0.01, 0.0};
    if (kingpin::march(k, pose, t, next).status != SolveStatus::ok) break;
    t = next;
  }
  CHECK(std::fabs(t.travel) <= std::fabs(in));
  CHECK(std::fabs(in - t.travel) <= 0.02);
}

}  // namespace

TEST_GROUP(KinematicsMarch) {
  kingpin::CornerGeometry<double> g = geometries::fs_front();
  kingpin::Linkage<double> k{};
  void setup() override {
    CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  }
};

TEST(KinematicsMarch, SameAnswerHoweverThePathIsCut) {
  const double rack = 12.0;
  const Target<double> design = {0.0, 0.0};
  const Target<double> end = {50.0, rack};
  // One call.
  Pose<double> one = kingpin::design_pose(k);
  const SolveReport<double> r = kingpin::march(k, one, design, end);
  check_report(r);
  LONGS_EQUAL(25, r.substeps);  // 50 mm in sub-steps of at most 2 mm
  CHECK(r.reached.travel == end.travel && r.reached.rack == end.rack);
  // Fifty calls of 1 mm (rack scaled along).
  Pose<double> fifty = kingpin::design_pose(k);
  Target<double> at = design;
  for (int i = 1; i <= 50; ++i) {
    const Target<double> to = {static_cast<double>(i), rack * i / 50.0};
    check_report(kingpin::march(k, fifty, at, to));
    at = to;
  }
  // Seven uneven calls.
  Pose<double> seven = kingpin::design_pose(k);
  const double stops[7] = {3.0, 11.0, 12.5, 20.0, 33.0, 41.7, 50.0};
  at = design;
  for (double stop : stops) {
    const Target<double> to = {stop, rack * stop / 50.0};
    check_report(kingpin::march(k, seven, at, to));
    at = to;
  }
  CHECK(pose_gap(one, fifty) <= 1e-9);
  CHECK(pose_gap(one, seven) <= 1e-9);
}

TEST(KinematicsMarch, UnreachableBump) { check_unreachable(k, g, 1000.0); }

TEST(KinematicsMarch, UnreachableDroop) { check_unreachable(k, g, -1000.0); }

TEST(KinematicsMarch, UnreachableRack) {
  Pose<double> pose = kingpin::design_pose(k);
  const SolveReport<double> r =
      kingpin::march(k, pose, Target<double>{0.0, 0.0}, Target<double>{0.0, 1000.0});
  CHECK(r.status != SolveStatus::ok);
  CHECK(oracle::ExactOracle(g).solve(0.0, r.reached.rack).solved);
}

// The chord method against Newton's, in double: from a solved neighbour it
// reaches the same pose, to the exact engine's tolerance, and that is the
// oracle's pose.
TEST(KinematicsMarch, ChordNewtonAgreesWithNewtonAndTheOracle) {
  const oracle::ExactOracle o(g);
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 6; ++i) {
      const double travel = -60.0 + 20.0 * i, rack = -20.0 + 10.0 * j;
      Pose<double> start = kingpin::design_pose(k);
      const Target<double> from = {travel, rack};
      CHECK(kingpin::march(k, start, Target<double>{0.0, 0.0}, from).status == SolveStatus::ok);
      const Target<double> to = {travel + 5.0, rack + 2.5};
      Pose<double> chord = start, full = start;
      SolveStatus sc = SolveStatus::singular, sf = sc;
      const int used = kingpin::chord_newton(k, chord, to, sc);
      CHECK(sc == SolveStatus::ok);
      CHECK(used >= 1 && used <= kingpin::kMaxNewtonIterations);
      CHECK(kingpin::newton(k, full, to, sf) >= 0);
      double r[kingpin::kUnknowns];
      kingpin::residuals(k, chord, to, r);
      for (double v : r) CHECK(std::fabs(v) <= kingpin::Math<double>::newton_tolerance());
      CHECK(pose_gap(chord, full) <= 1e-9);
      const oracle::Solution s = o.solve(to.travel, to.rack);
      CHECK(s.solved);
      CHECK(geometries::distance(s.pose.ubj, chord.ubj) <= 1e-9);
      CHECK(geometries::distance(s.pose.tro, chord.tro) <= 1e-9);
    }
}

// From far away (design to anywhere in the range in one call) the chord
// method refactors where its steps slow down and still converges within
// the bound, wherever Newton's method does. With one factorisation kept
// throughout it would not (checked here: the cases are not easy ones).
TEST(KinematicsMarch, ChordNewtonFromAFarStart) {
  const oracle::ExactOracle o(g);
  int one_factorisation_fails = 0;
  for (double travel : {-60.0, -30.0, 10.0, 30.0, 60.0})
    for (double rack : {0.0, 10.0, 20.0}) {
      const Target<double> t = {travel, rack};
      Pose<double> pose = kingpin::design_pose(k), full = pose;
      SolveStatus status = SolveStatus::singular;
      CHECK(kingpin::newton(k, full, t, status) >= 0);
      const int used = kingpin::chord_newton(k, pose, t, status);
      CHECK(status == SolveStatus::ok);
      CHECK(used >= 1 && used <= kingpin::kMaxNewtonIterations);
      const oracle::Solution s = o.solve(travel, rack);
      CHECK(s.solved);
      CHECK(geometries::distance(s.pose.lbj, pose.lbj) <= 1e-9);
      CHECK(geometries::distance(s.pose.tro, pose.tro) <= 1e-9);
      // The same steps with the design factorisation kept throughout.
      kingpin::LuFactors<double, kingpin::kUnknowns> f{};
      Pose<double> kept = kingpin::design_pose(k);
      kingpin::jacobian(k, kept, rack, f.lu);
      CHECK(kingpin::lu_factor(f));
      double r[kingpin::kUnknowns], dx[kingpin::kUnknowns];
      bool converged = false;
      for (int it = 0; it <= kingpin::kMaxNewtonIterations && !converged; ++it) {
        kingpin::residuals(k, kept, t, r);
        converged = kingpin::detail::max_abs(r) <= kingpin::Math<double>::newton_tolerance();
        if (converged || it == kingpin::kMaxNewtonIterations) break;
        kingpin::lu_solve(f, r, dx);
        kingpin::detail::apply_step(kept, dx);
      }
      if (!converged) ++one_factorisation_fails;
    }
  CHECK(one_factorisation_fails > 0);
}

// Out of reach, the chord method fails as Newton's does, never reporting ok.
TEST(KinematicsMarch, ChordNewtonReportsUnreachable) {
  const Target<double> far[] = {{400.0, 0.0}, {-400.0, 0.0}, {0.0, 400.0}};
  for (const Target<double>& t : far) {
    Pose<double> pose = kingpin::design_pose(k);
    SolveStatus status = SolveStatus::ok;
    CHECK_EQUAL(-1, kingpin::chord_newton(k, pose, t, status));
    CHECK(status != SolveStatus::ok);
    CHECK_FALSE(oracle::ExactOracle(g).solve(t.travel, t.rack).solved);
  }
}

// A march policy of longer chord sub-steps cuts the path into fewer of
// them and ends at the same pose.
TEST(KinematicsMarch, LongChordSubstepsReachTheSamePose) {
  const Target<double> design = {0.0, 0.0}, end = {50.0, 12.0};
  Pose<double> exact = kingpin::design_pose(k), chord = exact;
  check_report(kingpin::march(k, exact, design, end));
  const SolveReport<double> r =
      kingpin::march(k, chord, design, end, kingpin::MarchPolicy{8, kingpin::NewtonKind::chord});
  check_report(r);
  LONGS_EQUAL(7, r.substeps);  // 50 mm in sub-steps of at most 8 mm
  CHECK(pose_gap(exact, chord) <= 1e-9);
}
