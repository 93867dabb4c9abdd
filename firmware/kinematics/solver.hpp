// The fixed-step incremental solver: march from a solved pose toward a
// target in equal sub-steps no longer than a policy's step (kMarchStepMm by
// default), and close every sub-step with Newton's method warm-started from
// the previous one.
//
// Worst case per call: kMaxSubsteps * kMaxNewtonIterations Newton
// iterations, each at most one Jacobian and its factorisation, one residual
// evaluation and one 9 x 9 solve, plus one residual evaluation per
// sub-step; both bounds are compile-time constants, whatever the policy.
#pragma once

#include "kinematics/linear_solve.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"

namespace kingpin {

constexpr int kMarchStepMm = 2;           // longest sub-step, in travel or rack
constexpr int kMaxSubsteps = 256;         // longer paths take longer sub-steps
constexpr int kMaxNewtonIterations = 12;  // per sub-step
// The chord method keeps a Jacobian factorisation while each step shrinks
// the worst residual at least this many times over. Demanding: a slower
// chord would spend the iteration bound (at 4x, a one-call solve from
// design to travel 10, rack 20 of the FS front corner did not converge in
// 12 iterations; at 16x every such far start converges within 8, and the
// table build's steps, which contract far faster, are unaffected).
constexpr int kChordContraction = 16;

// How a march closes its sub-steps.
enum class NewtonKind : unsigned char {
  full,   // a fresh Jacobian every iteration (quadratic convergence)
  chord,  // one factorisation reused while it converges fast (chord_newton)
};

struct MarchPolicy {
  int step_mm;  // longest sub-step, in travel or rack (>= 1)
  NewtonKind newton;
};

// The simulator's: short sub-steps, full Newton.
constexpr MarchPolicy kExactMarch = {kMarchStepMm, NewtonKind::full};

enum class SolveStatus : unsigned char {
  ok,
  not_converged,  // the links cannot close there (or not from this branch)
  singular,       // the Jacobian lost rank: a limit of the linkage's travel
  overflow,       // an iterate left +-kMaxPoseMm, where the number type's
                  // products would no longer be exact (fixed point saturates)
};

// No joint of a pose the linkage can reach lies further from the origin
// than 8 kMaxCoordinateMm per coordinate: the ball joints lie within a link
// (at most the 10 m cube's diagonal, 3.5 kMaxCoordinateMm) of a chassis
// point, and TRO within the upright's size of them. An iterate beyond that
// is diverging, and the solver says so before a product of its coordinates
// can leave what the fixed-point type holds exactly (squared distances up
// to 3 (80 m)^2 ~ 2e10 mm^2, against Q39.24's 5.5e11).
constexpr int kMaxPoseMm = 8 * kMaxCoordinateMm;

template <typename T>
struct SolveReport {
  SolveStatus status;
  int iterations;  // Newton iterations over all sub-steps
  int substeps;
  Target<T> reached;  // last target solved (the requested one when ok)
};

namespace detail {

template <typename T>
constexpr T max_abs(const T (&r)[kUnknowns]) {
  T m = Math<T>::abs(r[0]);
  for (int i = 1; i < kUnknowns; ++i)
    if (Math<T>::abs(r[i]) > m) m = Math<T>::abs(r[i]);
  return m;
}

// Applies a Newton step; false when the new pose leaves +-kMaxPoseMm.
template <typename T>
constexpr bool apply_step(Pose<T>& p, const T (&dx)[kUnknowns]) {
  Vec3<T>* const blocks[3] = {&p.ubj, &p.lbj, &p.tro};
  const T bound = Math<T>::from_int(kMaxPoseMm);
  bool inside = true;
  for (int b = 0; b < 3; ++b) {
    blocks[b]->x = blocks[b]->x - dx[3 * b];
    blocks[b]->y = blocks[b]->y - dx[3 * b + 1];
    blocks[b]->z = blocks[b]->z - dx[3 * b + 2];
    inside = inside && Math<T>::abs(blocks[b]->x) <= bound && Math<T>::abs(blocks[b]->y) <= bound &&
             Math<T>::abs(blocks[b]->z) <= bound;
  }
  return inside;
}

// Sub-steps needed so that no sub-step exceeds step_mm in either input.
template <typename T>
constexpr int substeps_for(const Target<T>& from, const Target<T>& to, int step_mm = kMarchStepMm) {
  const T dt = Math<T>::abs(to.travel - from.travel);
  const T dr = Math<T>::abs(to.rack - from.rack);
  const T span = dt > dr ? dt : dr;
  const T step = Math<T>::from_int(step_mm);
  int n = 1;
  while (n < kMaxSubsteps && span > Math<T>::from_int(n) * step) ++n;
  return n;
}

// The verdict once the iteration bound is used up: converged in exactly
// kMaxNewtonIterations iterations, or not at all.
template <typename T>
constexpr int after_last_iteration(const Linkage<T>& k, const Pose<T>& pose, const Target<T>& t,
                                   SolveStatus& status) {
  T r[kUnknowns] = {};
  residuals(k, pose, t, r);
  if (max_abs(r) <= Math<T>::newton_tolerance()) {
    status = SolveStatus::ok;
    return kMaxNewtonIterations;
  }
  status = SolveStatus::not_converged;
  return -1;
}

}  // namespace detail

// Newton's method at a fixed target, from the warm start in `pose`.
// Returns the iterations used, or -1 when it did not converge (pose is then
// unspecified). `status` tells why.
template <typename T>
constexpr int newton(const Linkage<T>& k, Pose<T>& pose, const Target<T>& t, SolveStatus& status) {
  T r[kUnknowns] = {};
  LuFactors<T, kUnknowns> f = {};  // the Jacobian, factored in place
  T dx[kUnknowns] = {};
  const T tol = Math<T>::newton_tolerance();
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    residuals(k, pose, t, r);
    if (detail::max_abs(r) <= tol) {
      status = SolveStatus::ok;
      return it;
    }
    jacobian(k, pose, t.rack, f.lu);
    if (!lu_factor(f)) {
      status = SolveStatus::singular;
      return -1;
    }
    lu_solve(f, r, dx);
    if (!detail::apply_step(pose, dx)) {
      status = SolveStatus::overflow;
      return -1;
    }
  }
  return detail::after_last_iteration(k, pose, t, status);
}

// The chord method (modified Newton): Newton's method that factors the
// Jacobian once, at the start, and keeps solving with that factorisation
// while each step shrinks the worst residual at least kChordContraction
// times over. A step that does less is retried from where it started with
// a freshly factored Jacobian, i.e. as an ordinary Newton step (from where
// it ended instead, when it still got the residual below where it started
// that step: a fresh factorisation there is at least as good). Same
// contract, tolerance and bound as newton(): at most kMaxNewtonIterations
// iterations, each at most one residual evaluation, one factorisation and
// one solve. Cheap when the start is close (a solve costs a fraction of a
// factorisation); for a far start it falls back to Newton step by step.
template <typename T>
constexpr int chord_newton(const Linkage<T>& k, Pose<T>& pose, const Target<T>& t,
                           SolveStatus& status) {
  T r[kUnknowns] = {};
  T dx[kUnknowns] = {};
  LuFactors<T, kUnknowns> f = {};
  const T tol = Math<T>::newton_tolerance();
  const T contraction = Math<T>::from_int(kChordContraction);
  bool factored_here = false;  // f was factored at the start of the last step
  Pose<T> before = pose;       // where the last step started, and its residuals
  T before_r[kUnknowns] = {};
  T before_worst = Math<T>::from_int(0);
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    residuals(k, pose, t, r);
    T worst = detail::max_abs(r);
    if (worst <= tol) {
      status = SolveStatus::ok;
      return it;
    }
    const bool stalled = it > 0 && !factored_here && worst * contraction > before_worst;
    if (it == 0 || stalled) {
      if (stalled && !(worst < before_worst)) {  // the step did not help: undo it
        pose = before;
        for (int i = 0; i < kUnknowns; ++i) r[i] = before_r[i];
        worst = before_worst;
      }
      jacobian(k, pose, t.rack, f.lu);
      if (!lu_factor(f)) {
        status = SolveStatus::singular;
        return -1;
      }
      factored_here = true;
    } else {
      factored_here = false;
    }
    before = pose;
    for (int i = 0; i < kUnknowns; ++i) before_r[i] = r[i];
    before_worst = worst;
    lu_solve(f, r, dx);
    if (!detail::apply_step(pose, dx)) {
      status = SolveStatus::overflow;
      return -1;
    }
  }
  return detail::after_last_iteration(k, pose, t, status);
}

// Marches `pose`, solved at `from`, to `to`, as `policy` says. On failure
// `pose` holds the last solved sub-step and the report says which target
// that was.
template <typename T>
constexpr SolveReport<T> march(const Linkage<T>& k, Pose<T>& pose, const Target<T>& from,
                               const Target<T>& to, const MarchPolicy& policy = kExactMarch) {
  const int n = detail::substeps_for(from, to, policy.step_mm);
  const T steps = Math<T>::from_int(n);
  SolveReport<T> report = {SolveStatus::ok, 0, n, from};
  for (int i = 1; i <= n; ++i) {
    const T f = Math<T>::from_int(i) / steps;
    const Target<T> t = {i == n ? to.travel : from.travel + f * (to.travel - from.travel),
                         i == n ? to.rack : from.rack + f * (to.rack - from.rack)};
    Pose<T> trial = pose;
    SolveStatus status = SolveStatus::ok;
    const int used = policy.newton == NewtonKind::chord ? chord_newton(k, trial, t, status)
                                                        : newton(k, trial, t, status);
    if (used < 0) {
      report.status = status;
      report.substeps = i;
      return report;
    }
    report.iterations += used;
    report.reached = t;
    pose = trial;
  }
  return report;
}

}  // namespace kingpin
