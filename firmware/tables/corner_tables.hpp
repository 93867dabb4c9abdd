// Per-geometry lookup tables of the alignment characteristics, built once
// by the fixed-point solver and read in O(1) by the real-time path.
//
// Each quantity is a tensor-product cubic spline over the domain: the
// interpolating spline of the exact values at (kTravelIntervals + 1) x
// (kRackIntervals + 1) evenly spaced nodes, clamped at the domain's edges
// to the exact slopes there (from the solver's Jacobian, by the
// implicit-function theorem). It is stored in B-spline form: one
// coefficient per node plus one beyond each edge, so an estimate is a
// 4 x 4 weighted sum of coefficients with positive weights summing to one
// (docs/core.md says why this and not the Catmull-Rom or Hermite tables).
// Rear corners (not steered) ignore the rack and fill every rack row alike.
// Coefficients are int32 in Q15.16 (degrees or mm x 2^16).
//
// Storage: 6 x 23 x 23 x 4 bytes = 12,696 bytes per corner (<= 16 KiB),
// 1,196 for a damper sensor's travel and 726 for the contact point.
#pragma once

#include <stdint.h>

#include "fixed/fixed.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin::tables {

using fixed::Fixed;

constexpr int kTravelIntervals = 20;  // the domain's cells along travel
constexpr int kRackIntervals = 20;
constexpr int kTravelNodes = kTravelIntervals + 1;  // solved nodes, the edges included
constexpr int kRackNodes = kRackIntervals + 1;
constexpr int kTravelCoefficients = kTravelIntervals + 3;  // B-spline coefficients per line
constexpr int kRackCoefficients = kRackIntervals + 3;
constexpr int kValueFractionBits = 16;

// The tabled quantities, in the order of every per-quantity array here
// (Estimate::value, CornerTables::coefficients, Accuracy's). The host's
// column registry (host/model/characteristic.hpp) maps each to its column.
enum class Quantity : uint8_t { camber, toe, caster, kpi, scrub, trail };
constexpr int kQuantities = 6;

// Quantity q's index into the per-quantity arrays.
constexpr int index_of(Quantity q) { return static_cast<int>(q); }
// The quantity at index i (0 <= i < kQuantities).
constexpr Quantity quantity_at(int i) { return static_cast<Quantity>(i); }
// Whether q is a length (mm; scrub, trail) rather than an angle (deg).
constexpr bool is_length(Quantity q) { return q == Quantity::scrub || q == Quantity::trail; }

// The accuracy budget against the exact solver: 0.005 deg for the angles,
// 0.05 mm for scrub and trail.
constexpr int kAngleBudgetPerDegree = 200;  // budget = 1/200 deg
constexpr int kLengthBudgetPerMm = 20;      // budget = 1/20 mm
// Quantity q's budget, in its unit.
constexpr Fixed budget_of(Quantity q) {
  return Fixed::from_ratio(1, is_length(q) ? kLengthBudgetPerMm : kAngleBudgetPerDegree);
}

// What the corner's travel sensor measures (the RideHeight frame's Travel
// signal): the wheel centre's travel, or the damper's length change from
// design (longer positive), which the tables turn into wheel travel.
enum class TravelInput : uint8_t { wheel_travel, damper };

struct Domain {
  Fixed travel_min;  // mm of wheel travel
  Fixed travel_max;
  Fixed rack_min;  // mm; ignored when not steered
  Fixed rack_max;
  bool steered;  // false: a rear corner, travel only
  TravelInput input = TravelInput::wheel_travel;
};

// Wheel travel from the damper's length change, for a damper sensor: the
// inverse of the length curve at each rack (a monotonic length, checked at
// configuration), as a clamped bicubic spline over (length change, rack)
// like the quantities, on every other rack node of the tables. It spans the
// length changes the whole travel domain reaches at every rack; beyond, the
// input is clamped and flagged.
constexpr int kDamperIntervals = kTravelIntervals;  // along the length change
constexpr int kDamperRackIntervals = kRackIntervals / 2;
constexpr int kDamperCoefficients = kDamperIntervals + 3;
constexpr int kDamperRackCoefficients = kDamperRackIntervals + 3;
static_assert(kRackIntervals % 2 == 0, "the damper table uses every other rack node");

struct DamperTable {
  Fixed length_min;  // mm of length change from design
  Fixed length_max;
  Fixed length_step;
  Fixed inv_length_step;
  Fixed rack_step;  // over the tables' rack domain
  Fixed inv_rack_step;
  int32_t coefficients[kDamperRackCoefficients][kDamperCoefficients];  // wheel travel, mm, Q15.16
};

// The contact point's position over the domain, for the module's ground
// plane (camber to the road, module/road_plane.hpp): at every other node
// of the tables (kContactNodes along each axis; one row, rack 0, for a rear
// corner), exact from the build's node poses, read bilinearly. In the
// corner frame: X (outboard), Y less the travel (the rise beyond the wheel
// centre's: R (cos c0 - cos c) and the rounding of the design), Z
// (forward); int16 in 1/128 mm (+-256 mm).
constexpr int kContactIntervals = kTravelIntervals / 2;
constexpr int kContactRackIntervals = kRackIntervals / 2;
constexpr int kContactNodes = kContactIntervals + 1;
constexpr int kContactRackNodes = kContactRackIntervals + 1;
constexpr int kContactFractionBits = 7;
static_assert(kTravelIntervals % 2 == 0, "the contact table uses every other travel node");

struct ContactTable {
  int16_t node[3][kContactRackNodes][kContactNodes];  // [x, y - travel, z][rack][travel]
};

struct CornerTables;
// The contact point at (travel, rack), both clamped to the domain as
// estimate() clamps them, in the corner frame (mm): x, y, z with y the
// height above the design ground (the travel added back); `travel` comes
// back clamped.
void contact_point(const CornerTables& t, Fixed& travel, Fixed rack, Vec3<Fixed>& xyz);

struct CornerTables {
  Domain domain;
  Fixed travel_step;  // mm between nodes
  Fixed rack_step;
  Fixed inv_travel_step;  // 1 / step (Q24 like any Fixed; estimate() multiplies
  Fixed inv_rack_step;    // its raw by the raw offset from min: a 64-bit Q48 product)
  // B-spline coefficients, Q15.16: [j][i] belongs to node (i - 1, j - 1);
  // row and column 0 and the last lie one step beyond the domain's edges.
  int32_t coefficients[kQuantities][kRackCoefficients][kTravelCoefficients];
  // The build's check (build_tables.hpp): the worst error found against
  // the exact solver as a share of its budget, per mille (1000: on the
  // budget; saturates at 65535).
  uint16_t budget_use_permille;
  DamperTable damper;  // for TravelInput::damper only
  ContactTable contact;
};

inline constexpr int kTableWords = kQuantities * kRackCoefficients * kTravelCoefficients +
                                   kDamperRackCoefficients * kDamperCoefficients;
static_assert(sizeof(int32_t) * kTableWords + sizeof(ContactTable) <= 16384,  // 16 KiB
              "table storage per steered corner must stay within 16 KiB");

struct Estimate {
  Fixed value[kQuantities];  // degrees (camber, toe, caster, KPI) or mm (scrub, trail)
  bool travel_clamped;       // travel was outside the domain: edge value used
  bool rack_clamped;
};

// O(1), bounded: two clamps, one 64-bit product per axis to locate the
// cell, the cubic B-spline weights along each axis, their 4 x 4 product
// kernel, and 96 multiply-adds (6 quantities x 16 coefficients), all
// 32 x 32 -> 64-bit (formats in corner_tables.cpp): weights and kernel in
// Q30, sums in Q46 int64, rounded once to the Q24 result. The kernel sums
// to exactly one.
Estimate estimate(const CornerTables& t, Fixed travel, Fixed rack);
// The same, written into `out` (every member): the module keeps each
// corner's last estimate, and this spares it a 56-byte copy per frame.
void estimate_into(const CornerTables& t, Fixed travel, Fixed rack, Estimate& out);

// The wheel travel a travel-sensor reading stands for (mm): the reading
// itself for a wheel-travel sensor; for a damper, the damper table's at
// `rack` (the rack ignored when not steered), `clamped` set when the
// reading lies beyond the table. O(1), one quantity's bicubic estimate.
Fixed wheel_travel(const CornerTables& t, Fixed reading, Fixed rack, bool& clamped);

// estimate_into() from a travel-sensor reading: wheel_travel() then the
// estimate; travel_clamped when either clamped.
void estimate_reading_into(const CornerTables& t, Fixed reading, Fixed rack, Estimate& out);

// For the build: one line of B-spline coefficients c (Q15.16, consecutive)
// at cell `cell` (its coefficients c[cell .. cell + 3]), fraction f (Q30,
// 0..2^30): the value and its derivative per unit of f.
struct LinePoint {
  Fixed value;
  Fixed slope;
};
LinePoint spline_point(const int32_t* c, int cell, uint32_t fraction);

// Travel and rack of node (i, j); i in [0, kTravelNodes), j in [0, kRackNodes).
Fixed node_travel(const CornerTables& t, int i);
Fixed node_rack(const CornerTables& t, int j);

}  // namespace kingpin::tables
