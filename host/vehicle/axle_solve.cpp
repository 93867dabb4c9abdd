#include "vehicle/axle_solve.hpp"

#include <cmath>

#include "common/format_fixed.hpp"
#include "common/math_double.hpp"
#include "common/unreachable_error.hpp"
#include "kinematics/solver.hpp"
#include "model/reachable.hpp"
#include "vehicle/wheel_on_ground.hpp"

namespace kingpin::host {
namespace {

// The contact patch's height on the ground of body normal n.
double height_of(const CornerModel& m, const CornerState& s, const Vec3<double>& n) {
  return ground_height(m, ground_contact_point(m.linkage, s.pose, m.to_corner_direction(n)), n);
}

// Marches a copy of one corner to `to` and keeps it when it gets there;
// false (the corner where it was) when a link cannot close on the way.
bool try_move(const CornerModel& m, CornerState& s, const Target<double>& to) {
  Pose<double> trial = s.pose;
  const SolveReport<double> r = march(m.linkage, trial, s.at, to);
  s.iterations += r.iterations;
  if (r.status != SolveStatus::ok) return false;
  s.pose = trial;
  s.at = to;
  return true;
}

// The axle's two corners at t = mean +- d: both moved, or neither.
struct AxleTry {
  const AxleModel& axle;
  const AxleGoal& goal;
  double rack[2];

  Target<double> target(int side, double d) const {
    return {side == 0 ? goal.mean_travel + d : goal.mean_travel - d, rack[side]};
  }

  bool move(AxleState& state, double d) const {
    CornerState left = state.side[0];
    CornerState right = state.side[1];
    const bool ok = try_move(axle.side[0], left, target(0, d)) && try_move(axle.side[1], right, target(1, d));
    // The work is counted either way.
    state.side[0].iterations = left.iterations;
    state.side[1].iterations = right.iterations;
    if (!ok) return false;
    state.side[0] = left;
    state.side[1] = right;
    return true;
  }

  // F: the left contact patch's height over the right's.
  double f(const AxleState& state) const {
    return height_of(axle.side[0], state.side[0], goal.normal) - height_of(axle.side[1], state.side[1], goal.normal);
  }
};

const char* axle_name(Axle a) { return a == Axle::front ? "front" : "rear"; }

// "front left travel -316.74 to 304.01 mm": the wheel's reach in travel at
// its rack, searched from travel 0 (not from where it stands, which may be
// the very edge, where the linkage locks).
std::string reach_text(const CornerModel& m, CornerId id, const CornerState& s) {
  Pose<double> pose = design_pose(m.linkage);
  Target<double> from = {0.0, s.at.rack};
  if (march(m.linkage, pose, {0.0, 0.0}, from).status != SolveStatus::ok) {
    pose = s.pose;
    from = s.at;
  }
  const ReachableSpan span = reachable_span(m.linkage, pose, from, {1.0, 0.0});
  const auto end = [](bool found, double v) { return found ? format_fixed(v, 2) : std::string("beyond"); };
  return std::string(corner_name(id)) + " travel " + end(span.low_found, span.low.travel) + " to " +
         end(span.high_found, span.high.travel) + " mm";
}

}  // namespace

AxleState design_state(const AxleModel& axle) {
  AxleState s;
  for (int i = 0; i < 2; ++i) {
    s.side[i].pose = design_pose(axle.side[static_cast<size_t>(i)].linkage);
    s.side[i].at = {0.0, 0.0};
  }
  return s;
}

void solve_axle(const AxleModel& axle, Axle which, const AxleGoal& goal, AxleState& state,
                const std::string& pose) {
  const double rack_left = axle.steered ? goal.rack : 0.0;
  const double rack_right = axle.steered ? 0.0 - goal.rack : 0.0;  // +0 at rest, as the left
  const AxleTry axle_try = {axle, goal, {rack_left, rack_right}};
  state.side[0].iterations = 0;
  state.side[1].iterations = 0;
  state.iterations = 0;
  // The warm start's d, or nearer 0 (both wheels at the mean) if the
  // corners cannot get there; if not even there, the mean travel itself is
  // out of a wheel's reach.
  double d = (state.side[0].at.travel - state.side[1].at.travel) / 2;
  for (int h = 0; !axle_try.move(state, d); ++h) {
    if (d == 0.0) {
      for (int side = 0; side < 2; ++side) {
        const CornerModel& m = axle.side[static_cast<size_t>(side)];
        Pose<double> trial = state.side[side].pose;
        if (march(m.linkage, trial, state.side[side].at, axle_try.target(side, 0.0)).status != SolveStatus::ok)
          throw UnreachableError(pose + ": the " + std::string(corner_name(corner_of(which, static_cast<Side>(side)))) +
                                 " wheel's " +
                                 unreachable_message(m.linkage, state.side[side].pose, state.side[side].at,
                                                     axle_try.target(side, 0.0)));
      }
      throw UnreachableError(pose + ": the " + axle_name(which) + " wheels cannot reach their mean travel " +
                             format_fixed(goal.mean_travel, 2) + " mm");
    }
    d = h < kMaxAxleHalvings ? d / 2 : 0.0;
  }
  double f = axle_try.f(state);
  // Newton on d with a backtracking line search: a step that takes a wheel
  // out of reach, or does not bring the patches closer, is halved.
  for (int it = 0; it < kMaxAxleIterations; ++it) {
    if (std::fabs(f) <= kAxleToleranceMm) {
      state.iterations = it;
      return;
    }
    double rate_left = 0.0, rate_right = 0.0;
    if (!ground_height_rate(axle.side[0].linkage, state.side[0].pose, rack_left,
                            axle.side[0].to_corner_direction(goal.normal), rate_left) ||
        !ground_height_rate(axle.side[1].linkage, state.side[1].pose, rack_right,
                            axle.side[1].to_corner_direction(goal.normal), rate_right))
      break;
    const double slope = rate_left + rate_right;
    if (!(std::fabs(slope) > Math<double>::singular_pivot())) break;
    const double step = -f / slope;
    bool taken = false;
    for (int h = 0; h <= kMaxAxleHalvings && !taken; ++h) {
      const double trial_d = d + std::ldexp(step, -h);
      AxleState trial = state;
      if (!axle_try.move(trial, trial_d)) {
        state.side[0].iterations = trial.side[0].iterations;
        state.side[1].iterations = trial.side[1].iterations;
        continue;
      }
      const double trial_f = axle_try.f(trial);
      if (std::fabs(trial_f) < std::fabs(f)) {
        state = trial;
        d = trial_d;
        f = trial_f;
        taken = true;
      } else {
        state.side[0].iterations = trial.side[0].iterations;
        state.side[1].iterations = trial.side[1].iterations;
      }
    }
    if (!taken) break;
  }
  if (std::fabs(f) <= kAxleToleranceMm) {
    state.iterations = kMaxAxleIterations;
    return;
  }
  const CornerId left_id = corner_of(which, Side::left);
  const CornerId right_id = corner_of(which, Side::right);
  throw UnreachableError(
      pose + " cannot be reached: the " + axle_name(which) +
      " contact patches do not come onto one ground plane within the wheels' reach (mean travel " +
      format_fixed(goal.mean_travel, 2) + " mm; " + reach_text(axle.side[0], left_id, state.side[0]) + ", " +
      reach_text(axle.side[1], right_id, state.side[1]) + "); nearest: " + format_fixed(std::fabs(f), 2) +
      " mm apart at " + corner_name(left_id) + " travel " + format_fixed(state.side[0].at.travel, 2) + " mm, " +
      corner_name(right_id) + " " + format_fixed(state.side[1].at.travel, 2) + " mm");
}

}  // namespace kingpin::host
