// Building a corner's tables with the fixed-point solver: once, at
// configuration, marching node to node so each solve is warm-started from
// its neighbour.
//
// Each node is first solved the cheap way: chord Newton (one Jacobian
// factorisation reused while it converges fast, kinematics/solver.hpp) in
// sub-steps of up to kTableMarchStepMm (one sub-step for the usual node
// spacing), starting from the pose extrapolated from the nodes solved
// before it along the same line of the grid. Only if that fails is the node
// marched the simulator's way (kExactMarch: 2 mm sub-steps, full Newton)
// from its neighbour; only if that fails too is it unreachable. Either way
// a node counts as solved only when every residual is within the solver's
// tolerance.
//
// Bounded: at most two marches per node (513 nodes for a steered corner),
// each at most kMaxSubsteps x kMaxNewtonIterations iterations.
#pragma once

#include "fixed/fixed_math.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/solver.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::tables {

// Longest sub-step of the table build's first try, mm in travel or rack:
// more than the node spacing of usual domains (5 x 2.5 mm for 120 x 40 mm),
// so a node is one chord-Newton solve from its neighbour. Newton still
// converges in two or three iterations from 8 mm away.
constexpr int kTableMarchStepMm = 8;
constexpr MarchPolicy kTableMarch = {kTableMarchStepMm, NewtonKind::chord};

// Domain bounds beyond this (mm) are a mistake, not a suspension: a grid
// node's position must fit Q15.16 like the values.
constexpr int kMaxDomainMm = 10000;

enum class BuildStatus : unsigned char {
  ok,
  bad_domain,    // min >= max, or a bound beyond +-kMaxDomainMm
  unreachable,   // a node cannot be solved: see travel/rack
  out_of_range,  // a value does not fit Q15.16 (|v| >= 32768)
};

struct BuildResult {
  BuildStatus status;
  Fixed travel;  // the failing node, for unreachable / out_of_range
  Fixed rack;
};

BuildResult build_tables(const Linkage<Fixed>& linkage, const Domain& domain,
                         CornerTables& out);

// One node of the build: `pose`, solved at `from`, moves to `at`. First the
// cheap way: chord Newton from `guess` when `at` is within one table
// sub-step of `from` (the table march from `pose` otherwise); failing that,
// the exact engine's march from `pose`. Returns false, leaving `pose` as it
// was, when neither solves it.
bool march_to_node(const Linkage<Fixed>& linkage, Pose<Fixed>& pose, const Pose<Fixed>& guess,
                   const Target<Fixed>& from, const Target<Fixed>& at);

}  // namespace kingpin::tables
