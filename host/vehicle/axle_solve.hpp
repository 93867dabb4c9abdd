// The per-axle conditions of a vehicle pose, on top of the corner solver:
// both contact patches on one plane of the given normal (the ground, as the
// body sees it), and the axle's mean wheel travel at the given value. With
// t_left = m + d and t_right = m - d, one unknown d and one condition
//   F(d) = n . (G_left - G_right) = 0
// (G a contact patch in the body frame, each wheel's lowest point along n,
// its design height counted as on the ground: wheel_on_ground.hpp), closed
// by Newton's method with the exact slope
//   F'(d) = n . dG_left/dtravel + n . dG_right/dtravel
// (kinematics/travel_rate.hpp), damped: a step that takes a wheel out of
// its reach, or does not bring the patches closer, is halved (up to
// kMaxAxleHalvings times), so a deep roll is reached from design in one
// go. Each corner marches to every iterate as the sweep's corner does
// (kinematics/solver.hpp). Bounded: at most kMaxAxleIterations steps of at
// most kMaxAxleHalvings + 1 trials, each two marches. Written symmetric in
// left and right, so a mirrored pose gives mirrored bits.
#pragma once

#include <string>

#include "kinematics/linkage.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// F is closed to this, mm: above the corner solver's own residual
// (Math<double>::newton_tolerance()), which limits how well G is known.
constexpr double kAxleToleranceMm = 1e-9;
// The bounds of the damped Newton on d (a step halved 20 times is a
// millionth of itself: beyond that it is not getting anywhere).
constexpr int kMaxAxleIterations = 24;
constexpr int kMaxAxleHalvings = 20;

struct CornerState {
  Pose<double> pose;
  Target<double> at = {0.0, 0.0};  // travel and (this corner's) rack solved
  int iterations = 0;              // corner Newton iterations of the last axle solve
};

struct AxleState {
  CornerState side[2];  // left, right
  int iterations = 0;   // Newton iterations of the axle condition
};

AxleState design_state(const AxleModel& axle);

struct AxleGoal {
  Vec3<double> normal;  // the ground's unit normal, body frame
  double mean_travel;   // mm
  double rack;          // mm, the car's: the left corner's, minus the right's
};

// From `state` (solved: the warm start) to `goal`. Throws UnreachableError
// naming `pose` (the vehicle inputs, as text): when a wheel cannot reach
// the mean travel itself, that wheel and its reachable range; when the
// contact patches do not come onto one plane within the wheels' reach (or
// the bounds), the axle, both wheels' reachable travel and how near the
// patches came.
void solve_axle(const AxleModel& axle, Axle which, const AxleGoal& goal, AxleState& state,
                const std::string& pose);

}  // namespace kingpin::host
