// Building a corner's tables with the fixed-point solver: once, at
// configuration, in three passes over the domain, each marching point to
// point so every solve is warm-started from its neighbour.
//
//  1. Nodes: the exact values at every node; at the nodes on the domain's
//     edges also the exact slopes across the edge: the pose's rate from
//     the implicit-function theorem (pose_rates(), one factorisation of the
//     Jacobian), then the alignment's along it (alignment_rate(), in
//     closed form).
//  2. Coefficients: the clamped cubic spline through the nodes, along
//     travel then along the rack (a constant tridiagonal solve per line),
//     in B-spline form (corner_tables.hpp).
//  3. A damper sensor: the damper's exact length change at the nodes of
//     every other rack line, splined along travel, checked monotonic and
//     inverted (Newton's method on each cell's cubic) into the damper
//     table, wheel travel over (length change, rack), splined likewise.
//  4. Check: the exact values at the centre of every cell and at the middle
//     of every edge cell's outer side against the tables' estimate there;
//     the worst error per quantity, and where, is the build's accuracy. A
//     cubic interpolant's error peaks mid-cell, and the spline's largest
//     errors sit at the domain's edges where the linkage bends fastest;
//     the host's `kingpin tables` samples 8 points per cell per axis on top.
//
// A point is first solved the cheap way: chord Newton (one Jacobian
// factorisation reused while it converges fast, kinematics/solver.hpp) in
// sub-steps of up to kTableMarchStepMm, starting from the pose extrapolated
// from the points solved before it along the same line. Only if that fails
// is it marched the simulator's way (kExactMarch: 2 mm sub-steps, full
// Newton) from its neighbour; only if that fails too is it unreachable.
//
// Bounded: at most two marches per point (441 nodes and 502 check points
// for a steered corner, their two spines included), each at most
// kMaxSubsteps x kMaxNewtonIterations iterations, one factorisation and two
// alignment rates per edge node, and 46 x 6 spline solves of 21 unknowns.
#pragma once

#include "fixed/fixed_math.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/solver.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::tables {

// Longest sub-step of the table build's first try, mm in travel or rack:
// more than the node spacing of usual domains (6 x 2 mm for 120 x 40 mm),
// so a point is one chord-Newton solve from its neighbour. Newton still
// converges in two or three iterations from 8 mm away.
constexpr int kTableMarchStepMm = 8;
constexpr MarchPolicy kTableMarch = {kTableMarchStepMm, NewtonKind::chord};

// Domain bounds beyond this (mm) are a mistake, not a suspension: a node's
// position must fit Q15.16 like the values.
constexpr int kMaxDomainMm = 10000;

enum class BuildStatus : unsigned char {
  ok,
  bad_domain,            // min >= max, or a bound beyond +-kMaxDomainMm
  unreachable,           // a node or check point cannot be solved (or its slope
                         // taken: the Jacobian is singular there): see travel/rack
  out_of_range,          // a value or coefficient does not fit Q15.16 (|v| >= 32768)
  over_budget,           // built, but the check found an error beyond the budget:
                         // see accuracy (the tables are complete, not to be trusted)
  damper_not_monotonic,  // a damper input whose length does not change with
                         // travel one way, at least kMinDamperRatePerMille mm per
                         // 1000 mm, over the whole domain (or whose lengths at the
                         // rack lines share no span): see travel/rack
  no_damper,             // a damper input on a geometry without a damper
};

// A damper sensor's length must change at least this much per 1000 mm of
// wheel travel everywhere in the domain, so that its inverse (the travel)
// is well defined and no steeper than 20 mm of travel per mm of damper.
constexpr int kMinDamperRatePerMille = 50;

// The check pass's findings.
struct Accuracy {
  Fixed error[kQuantities];   // worst |estimate - exact| at the check points
  Fixed travel[kQuantities];  // where each was found
  Fixed rack[kQuantities];
  int worst;   // the quantity with the largest share of its budget
  int points;  // check points compared
  // A damper sensor: the estimates from the damper's exact length change
  // there count too, at every check point the damper table spans
  // (damper_points of them); and the worst wheel travel it gave, off the
  // exact travel, mm.
  int damper_points;
  Fixed damper_travel_error;
};

struct BuildResult {
  BuildStatus status;
  Fixed travel;  // the failing point, for unreachable / out_of_range
  Fixed rack;
  Accuracy accuracy;  // for ok and over_budget
};

BuildResult build_tables(const Linkage<Fixed>& linkage, const Domain& domain, CornerTables& out);

// Pass 2 (in the header for its tests): pass 1's node values and edge
// slopes (the layout NodeVisit in build_tables.cpp writes) into B-spline
// coefficients, in place, for every quantity. Returns ok, or out_of_range
// with `failed` at the node whose coefficient does not fit Q15.16 (a slot
// beyond an end: that end's node).
BuildStatus solve_coefficients(CornerTables& t, Target<Fixed>& failed);

// Pass 3, for a damper input (in the header for its tests): the damper
// table from the length changes pass 1 stored in t.damper.coefficients,
// row r for rack node 2 (r - 1) (rows 1 and on; one row, rack 0, when not
// steered), slots 1..kTravelNodes the nodes' length change from design and
// slots 0 and kTravelCoefficients - 1 its travel slopes at the edges times
// the node spacing; t.domain, its steps set. Returns ok, or with `failed`
// where: out_of_range at the node whose coefficient does not fit Q15.16
// (for the inverted table, at the travel of its length node; along the
// rack, to within one length step's travel);
// damper_not_monotonic at the node starting the cell where the length
// turns or changes too slowly (an edge for the end slopes), or at the end
// of a line whose lengths leave the others' span.
BuildStatus solve_damper(CornerTables& t, Target<Fixed>& failed);

// One point of the build: `pose`, solved at `from`, moves to `at`. First
// the cheap way: chord Newton from `guess` when `at` is within one table
// sub-step of `from` (the table march from `pose` otherwise); failing that,
// the exact engine's march from `pose`. Returns false, leaving `pose` as it
// was, when neither solves it.
bool march_to_node(const Linkage<Fixed>& linkage, Pose<Fixed>& pose, const Pose<Fixed>& guess,
                   const Target<Fixed>& from, const Target<Fixed>& at);

}  // namespace kingpin::tables
