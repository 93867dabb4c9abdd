// The per-corner lookup tables: built by the fixed-point solver
// (tables::build_tables), read by tables::estimate. Estimates are held to
// the exact double solver over the whole domain of every geometry of the
// test set (8 points per cell per axis, the edges included), at the nodes
// to the table's own quantisation; the build's own check, its failure
// modes (an over-budget domain among them) and the clamping at the
// domain's edges are checked.
#include <math.h>
#include <stdio.h>

#include <string>

#include "calibration/host_tables.hpp"
#include "common/fixed_convert.hpp"
#include "common/math_double.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "model/geometry_file.hpp"
#include "module/configure.hpp"
#include "support/exact_oracle.hpp"
#include "support/fixed_helpers.hpp"
#include "support/test_geometries.hpp"
#include "tables/build_tables.hpp"
#include "tables/corner_tables.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::Worst;
using kingpin::CornerGeometry;
using kingpin::Linkage;
using kingpin::fixed::Fixed;
using kingpin::host::to_double;
using kingpin::host::to_fixed;
namespace tables = kingpin::tables;

namespace {

// Interpolation budget off the grid.
constexpr double kAngleTol = 0.005;  // deg
constexpr double kLenTol = 0.05;     // mm
// At a node the spline gives back the node's value to its rounding: the
// node value's and two passes' of coefficients' Q15.16 rounding (half of
// 2^-16 each, the coefficients' summed with weights of total one), plus the
// fixed-point solver's own error (fixed_solver_test measures ~1e-5 deg and
// ~5e-5 mm; allowed here twice that).
constexpr double kQ16Half = 1.0 / 131072.0;
constexpr double kNodeAngleTol = 3 * kQ16Half + 2e-5;
constexpr double kNodeLenTol = 3 * kQ16Half + 1e-4;

const char* const kNames[tables::kQuantities] = {"camber", "toe",   "caster",
                                                 "KPI",    "scrub", "trail"};
bool is_length(int q) { return tables::is_length(tables::quantity_at(q)); }

Linkage<Fixed> fixed_linkage(const CornerGeometry<double>& g) {
  Linkage<Fixed> k{};
  CHECK(kingpin::make_linkage(to_fixed(g), k).fault == kingpin::GeometryFault::none);
  return k;
}

Linkage<double> double_linkage(const CornerGeometry<double>& g) {
  Linkage<double> k{};
  CHECK(kingpin::make_linkage(g, k).fault == kingpin::GeometryFault::none);
  return k;
}

CornerGeometry<double> fs_rear() {
  return kingpin::host::load_geometry(fixed_helpers::example_path("fs_rear.toml")).design.geometry;
}

tables::Domain front_domain() {
  return {to_fixed(-60.0), to_fixed(60.0), to_fixed(-20.0), to_fixed(20.0), true};
}

tables::Domain rear_domain() { return {to_fixed(-60.0), to_fixed(60.0), Fixed(), Fixed(), false}; }

// Built once: 12 KiB each, no heap.
const tables::CornerTables& front_tables() {
  static tables::CornerTables t{};
  static bool built = false;
  if (!built) {
    const tables::BuildResult r =
        tables::build_tables(fixed_linkage(geometries::fs_front()), front_domain(), t);
    CHECK(r.status == tables::BuildStatus::ok);
    built = true;
  }
  return t;
}

const tables::CornerTables& rear_tables() {
  static tables::CornerTables t{};
  static bool built = false;
  if (!built) {
    const tables::BuildResult r = tables::build_tables(fixed_linkage(fs_rear()), rear_domain(), t);
    CHECK(r.status == tables::BuildStatus::ok);
    built = true;
  }
  return t;
}

// The exact values at one target, from the double engine warm-started from
// the previous target.
struct Exact {
  Linkage<double> k;
  kingpin::Pose<double> pose;
  kingpin::Target<double> at;
  explicit Exact(const CornerGeometry<double>& g)
      : k(double_linkage(g)), pose(kingpin::design_pose(k)), at{0.0, 0.0} {}
  void values(double travel, double rack, double (&out)[tables::kQuantities]) {
    const kingpin::Target<double> to = {travel, rack};
    const kingpin::SolveReport<double> r = kingpin::march(k, pose, at, to);
    CHECK(r.status == kingpin::SolveStatus::ok);
    at = to;
    const kingpin::Alignment<double> a = kingpin::alignment(k, pose);
    const double v[tables::kQuantities] = {a.camber_deg, a.toe_deg,  a.caster_deg,
                                           a.kpi_deg,    a.scrub_mm, a.trail_mm};
    for (int q = 0; q < tables::kQuantities; ++q) out[q] = v[q];
  }
};

std::string at_text(const char* what, double travel, double rack, double err) {
  char buf[200];
  snprintf(buf, sizeof buf, "%s off by %.3g at travel %.4f, rack %.4f", what, err, travel, rack);
  return buf;
}

struct Worsts {
  Worst q[tables::kQuantities];
  std::string text() const {
    std::string s;
    for (int i = 0; i < tables::kQuantities; ++i) {
      char buf[120];
      snprintf(buf, sizeof buf, "%s%s %.3g %s (%.2f, %.2f)", i ? ", " : "", kNames[i], q[i].error,
               is_length(i) ? "mm" : "deg", q[i].travel, q[i].rack);
      s += buf;
    }
    return s;
  }
};

// Estimates at travel_points x rack_points evenly spread over the domain
// (its edges included) against the exact solver.
Worsts check_off_grid(const tables::CornerTables& t, const CornerGeometry<double>& g,
                      int travel_points, int rack_points, double rack_min, double rack_max) {
  Worsts w;
  Exact exact(g);
  const double tmin = to_double(t.domain.travel_min), tmax = to_double(t.domain.travel_max);
  for (int j = 0; j < rack_points; ++j) {
    const double rack =
        rack_points == 1 ? 0.0 : rack_min + (rack_max - rack_min) * j / (rack_points - 1);
    for (int n = 0; n < travel_points; ++n) {
      const int i = (j % 2 == 0) ? n : travel_points - 1 - n;  // serpentine: small steps
      const double travel = tmin + (tmax - tmin) * i / (travel_points - 1);
      const tables::Estimate e = tables::estimate(t, to_fixed(travel), to_fixed(rack));
      if (e.travel_clamped || e.rack_clamped)
        FAIL(at_text("clamped inside the domain", travel, rack, 0.0).c_str());
      double v[tables::kQuantities];
      exact.values(travel, rack, v);
      for (int q = 0; q < tables::kQuantities; ++q) {
        const double err = fabs(to_double(e.value[q]) - v[q]);
        w.q[q].note(err, travel, rack);
        if (!(err <= (is_length(q) ? kLenTol : kAngleTol)))
          FAIL(at_text(kNames[q], travel, rack, err).c_str());
      }
    }
  }
  return w;
}

// The same, `per_cell` points per cell along each axis over the whole domain.
Worsts check_dense(const tables::CornerTables& t, const CornerGeometry<double>& g, int per_cell) {
  const int rack_points = t.domain.steered ? tables::kRackIntervals * per_cell + 1 : 1;
  return check_off_grid(t, g, tables::kTravelIntervals * per_cell + 1, rack_points,
                        to_double(t.domain.rack_min), to_double(t.domain.rack_max));
}

// The largest share of its budget any quantity uses.
double budget_share(const Worsts& w) {
  double s = 0.0;
  for (int q = 0; q < tables::kQuantities; ++q)
    s = fmax(s, w.q[q].error / (is_length(q) ? kLenTol : kAngleTol));
  return s;
}

// The estimate at every node against the exact solver.
Worsts check_nodes(const tables::CornerTables& t, const CornerGeometry<double>& g) {
  Worsts w;
  Exact exact(g);
  const int rows = t.domain.steered ? tables::kRackNodes : 1;
  for (int j = 0; j < rows; ++j)
    for (int n = 0; n < tables::kTravelNodes; ++n) {
      const int i = (j % 2 == 0) ? n : tables::kTravelNodes - 1 - n;
      const Fixed travel = tables::node_travel(t, i);
      const Fixed rack = t.domain.steered ? tables::node_rack(t, j) : Fixed();
      double v[tables::kQuantities];
      exact.values(to_double(travel), to_double(rack), v);
      const tables::Estimate e = tables::estimate(t, travel, rack);
      for (int q = 0; q < tables::kQuantities; ++q) {
        const double tol = is_length(q) ? kNodeLenTol : kNodeAngleTol;
        const double est = fabs(to_double(e.value[q]) - v[q]);
        w.q[q].note(est, to_double(travel), to_double(rack));
        if (!(est <= tol))
          FAIL(at_text((std::string("node estimate ") + kNames[q]).c_str(), to_double(travel),
                       to_double(rack), est)
                   .c_str());
      }
    }
  return w;
}

void check_same(const tables::Estimate& a, const tables::Estimate& b, const char* what) {
  for (int q = 0; q < tables::kQuantities; ++q)
    if (a.value[q] != b.value[q])
      FAIL((std::string(what) + ": " + kNames[q] + " differs from the edge value").c_str());
}

// The largest travel the oracle reaches at `rack` (bisection to 0.01 mm).
double oracle_limit(const oracle::ExactOracle& o, double rack, double lo, double hi) {
  CHECK(o.solve(lo, rack).solved);
  CHECK_FALSE(o.solve(hi, rack).solved);
  while (hi - lo > 0.01) {
    const double mid = 0.5 * (lo + hi);
    if (o.solve(mid, rack).solved)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

// --- the estimate's integer arithmetic against the same interpolation in
// double: the textbook cubic B-spline weights on the stored Q16
// coefficients, at the cell and fraction the table's own inv_step places x
// in. What is left is the firmware's intermediate rounding (Q30 fraction,
// weights and kernel, the Q24 result), which must stay far below the
// table's own quantisation.

struct RefCell {
  int index;  // the cell, 0-based: its coefficients start at index
  double f;
};

RefCell ref_locate(Fixed x, Fixed min, Fixed max, Fixed inv_step, int intervals) {
  const int64_t xr = x < min ? min.raw() : (x > max ? max.raw() : x.raw());
  // (x - min) * inv_step in units: both factors are exact doubles, and the
  // product (< 2^53 for a built table) rounds by at most 1e-16 relative.
  const double u = static_cast<double>(xr - min.raw()) * static_cast<double>(inv_step.raw()) /
                   (static_cast<double>(Fixed::kOne) * static_cast<double>(Fixed::kOne));
  int whole = static_cast<int>(floor(u));
  if (whole > intervals - 1) whole = intervals - 1;
  const double f = u - whole;
  return {whole, f > 1.0 ? 1.0 : f};
}

void ref_weights(double f, double (&w)[4]) {
  const double g = 1 - f;
  w[0] = g * g * g / 6;
  w[1] = (3 * f * f * f - 6 * f * f + 4) / 6;
  w[2] = (-3 * f * f * f + 3 * f * f + 3 * f + 1) / 6;
  w[3] = f * f * f / 6;
}

struct RefValue {
  double value;   // units (deg or mm)
  double spread;  // max - min of the 16 coefficients used
};

RefValue ref_estimate(const tables::CornerTables& t, Fixed travel, Fixed rack, int q) {
  const RefCell ct = ref_locate(travel, t.domain.travel_min, t.domain.travel_max, t.inv_travel_step,
                                tables::kTravelIntervals);
  const RefCell cr = t.domain.steered ? ref_locate(rack, t.domain.rack_min, t.domain.rack_max,
                                                   t.inv_rack_step, tables::kRackIntervals)
                                      : RefCell{0, 0.0};
  double wt[4], wr[4];
  ref_weights(ct.f, wt);
  ref_weights(cr.f, wr);
  RefValue r = {0.0, 0.0};
  double lo = 1e300, hi = -1e300;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const double v = t.coefficients[q][cr.index + j][ct.index + i] / 65536.0;
      r.value += wr[j] * wt[i] * v;
      lo = fmin(lo, v);
      hi = fmax(hi, v);
    }
  r.spread = hi - lo;
  return r;
}

// Firmware rounding bound: the Q24 result (half of 2^-24) plus the kernel's
// rounding, which only moves weight between nodes (about 20 x 2^-31 of it,
// acting on the spread of the values, not on their size).
double rounding_tolerance(double spread) { return 1e-7 + 2e-8 * spread; }

// Estimates at `n` random points (a quarter of them outside the domain) and
// at every node against the double reference; returns the worst difference.
double check_against_reference(const tables::CornerTables& t, int n, uint64_t seed) {
  fixed_helpers::Rng rng(seed);
  const double tmin = to_double(t.domain.travel_min), tmax = to_double(t.domain.travel_max);
  const double rmin = to_double(t.domain.rack_min), rmax = to_double(t.domain.rack_max);
  double worst = 0.0;
  auto one = [&](Fixed travel, Fixed rack) {
    const tables::Estimate e = tables::estimate(t, travel, rack);
    for (int q = 0; q < tables::kQuantities; ++q) {
      const RefValue r = ref_estimate(t, travel, rack, q);
      const double d = fabs(to_double(e.value[q]) - r.value);
      worst = fmax(worst, d);
      if (!(d <= rounding_tolerance(r.spread)))
        FAIL(at_text((std::string("reference ") + kNames[q]).c_str(), to_double(travel),
                     to_double(rack), d)
                 .c_str());
    }
  };
  for (int k = 0; k < n; ++k) {
    const double widen = k % 4 == 0 ? 0.2 : 0.0;  // some clamped inputs too
    const double tr = rng.uniform(tmin - widen * (tmax - tmin), tmax + widen * (tmax - tmin));
    const double rk = rng.uniform(rmin - widen * (rmax - rmin), rmax + widen * (rmax - rmin));
    one(to_fixed(tr), to_fixed(rk));
  }
  for (int i = 0; i < tables::kTravelNodes; ++i)
    for (int j = 0; j < tables::kRackNodes; ++j)
      one(tables::node_travel(t, i), tables::node_rack(t, j));
  one(t.domain.travel_min, t.domain.rack_min);
  one(t.domain.travel_max, t.domain.rack_max);
  return worst;
}

}  // namespace

TEST_GROUP(Tables){};

TEST(Tables, StorageWithinSixteenKiB) {
  CHECK(sizeof(tables::CornerTables::coefficients) <= 16 * 1024);
  LONGS_EQUAL(6 * 23 * 23 * 4, static_cast<long>(sizeof(tables::CornerTables::coefficients)));
}

TEST(Tables, FrontNodesMatchExactWithinQuantisation) {
  const Worsts w = check_nodes(front_tables(), geometries::fs_front());
  UT_PRINT(("fs_front tables vs exact, at nodes: " + w.text()).c_str());
}

TEST(Tables, RearEstimatesMatchExact) {
  const Worsts w = check_off_grid(rear_tables(), fs_rear(), 401, 1, 0.0, 0.0);
  UT_PRINT(("fs_rear tables vs exact, off grid: " + w.text()).c_str());
  const Worsts n = check_nodes(rear_tables(), fs_rear());
  UT_PRINT(("fs_rear tables vs exact, at nodes: " + n.text()).c_str());
}

TEST(Tables, RearIgnoresRack) {
  const tables::CornerTables& t = rear_tables();
  const double racks[] = {-1e6, -20.0, -0.5, 13.7, 35.0, 1e6};
  for (int i = 0; i <= 24; ++i) {
    const Fixed travel = to_fixed(-60.0 + 5.0 * i + 1.3 * (i % 3));
    const tables::Estimate base = tables::estimate(t, travel, Fixed());
    for (double rack : racks) {
      const tables::Estimate e = tables::estimate(t, travel, to_fixed(rack));
      check_same(e, base, "rear estimate at another rack");
      CHECK_FALSE(e.rack_clamped);
    }
  }
}

TEST(Tables, ClampsOutsideTheDomainToTheEdgeValue) {
  const tables::CornerTables& t = front_tables();
  const double travels_out[] = {-60.0001, -61.0, -100.0, -1e9, 60.0001, 65.0, 75.0, 1e9};
  const double racks_out[] = {-20.0001, -21.0, -1e6, 20.0001, 25.0, 1e6};
  const double travels_in[] = {-60.0, -33.3, 0.0, 12.5, 60.0};
  const double racks_in[] = {-20.0, -7.7, 0.0, 2.5, 20.0};
  auto edge = [](double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); };
  for (double tr : travels_out)
    for (double rk : racks_in) {
      const tables::Estimate e = tables::estimate(t, to_fixed(tr), to_fixed(rk));
      CHECK(e.travel_clamped);
      CHECK_FALSE(e.rack_clamped);
      check_same(e, tables::estimate(t, to_fixed(edge(tr, -60, 60)), to_fixed(rk)), "travel clamp");
    }
  for (double tr : travels_in)
    for (double rk : racks_out) {
      const tables::Estimate e = tables::estimate(t, to_fixed(tr), to_fixed(rk));
      CHECK_FALSE(e.travel_clamped);
      CHECK(e.rack_clamped);
      check_same(e, tables::estimate(t, to_fixed(tr), to_fixed(edge(rk, -20, 20))), "rack clamp");
    }
  for (double tr : travels_out)
    for (double rk : racks_out) {
      const tables::Estimate e = tables::estimate(t, to_fixed(tr), to_fixed(rk));
      CHECK(e.travel_clamped);
      CHECK(e.rack_clamped);
      check_same(e, tables::estimate(t, to_fixed(edge(tr, -60, 60)), to_fixed(edge(rk, -20, 20))),
                 "travel and rack clamp");
    }
  for (double tr : travels_in)
    for (double rk : racks_in) {
      const tables::Estimate e = tables::estimate(t, to_fixed(tr), to_fixed(rk));
      CHECK_FALSE(e.travel_clamped);
      CHECK_FALSE(e.rack_clamped);
    }
  // One LSB outside: clamped; on the edge: not.
  const Fixed lo = t.domain.travel_min, hi = t.domain.travel_max;
  CHECK(tables::estimate(t, Fixed::from_raw(lo.raw() - 1), Fixed()).travel_clamped);
  CHECK(tables::estimate(t, Fixed::from_raw(hi.raw() + 1), Fixed()).travel_clamped);
  CHECK_FALSE(tables::estimate(t, lo, Fixed()).travel_clamped);
  CHECK_FALSE(tables::estimate(t, hi, Fixed()).travel_clamped);
}

// The real-time path takes any input, however wild, in bounded time.
TEST(Tables, ExtremeInputsAreClamped) {
  const tables::CornerTables& t = front_tables();
  const Fixed big = Fixed::from_raw(Fixed::kMaxRaw), small = Fixed::from_raw(Fixed::kMinRaw);
  const Fixed ends[] = {big, small};
  for (Fixed tr : ends)
    for (Fixed rk : ends) {
      const tables::Estimate e = tables::estimate(t, tr, rk);
      CHECK(e.travel_clamped);
      CHECK(e.rack_clamped);
      const Fixed et = tr == big ? t.domain.travel_max : t.domain.travel_min;
      const Fixed er = rk == big ? t.domain.rack_max : t.domain.rack_min;
      check_same(e, tables::estimate(t, et, er), "extreme input");
    }
  const tables::Estimate r = tables::estimate(rear_tables(), big, small);
  CHECK(r.travel_clamped);
  CHECK_FALSE(r.rack_clamped);
  check_same(r, tables::estimate(rear_tables(), rear_tables().domain.travel_max, Fixed()),
             "extreme rear input");
}

// A node's cheap first try may fail (here: a guess with the ball joints
// coincident, where the Jacobian is singular); the exact march from the
// neighbour then solves it, to the oracle's pose.
TEST(Tables, NodeFallsBackToTheExactMarch) {
  const CornerGeometry<double> g = geometries::fs_front();
  const Linkage<Fixed> k = fixed_linkage(g);
  const kingpin::Target<Fixed> from = {to_fixed(20.0), to_fixed(5.0)};
  const kingpin::Target<Fixed> at = {to_fixed(25.0), to_fixed(5.0)};
  kingpin::Pose<Fixed> pose = kingpin::design_pose(k);
  CHECK(kingpin::march(k, pose, kingpin::Target<Fixed>{Fixed(), Fixed()}, from).status ==
        kingpin::SolveStatus::ok);
  kingpin::Pose<Fixed> bad = pose;
  bad.ubj = bad.lbj;
  kingpin::Pose<Fixed> alone = bad;
  kingpin::SolveStatus status = kingpin::SolveStatus::ok;
  LONGS_EQUAL(-1, kingpin::chord_newton(k, alone, at, status));  // the first try fails
  CHECK(status == kingpin::SolveStatus::singular);
  const oracle::Solution s = oracle::ExactOracle(g).solve(25.0, 5.0);
  CHECK(s.solved);
  CHECK(tables::march_to_node(k, pose, bad, from, at));
  const kingpin::Pose<double> p = fixed_helpers::to_double(pose);
  CHECK(geometries::distance(p.ubj, s.pose.ubj) <= 1e-4);
  CHECK(geometries::distance(p.lbj, s.pose.lbj) <= 1e-4);
  CHECK(geometries::distance(p.tro, s.pose.tro) <= 1e-4);
}

// A node out of reach: false, and the pose is left where it was.
TEST(Tables, NodeOutOfReachLeavesThePose) {
  const Linkage<Fixed> k = fixed_linkage(geometries::fs_front());
  kingpin::Pose<Fixed> pose = kingpin::design_pose(k);
  const kingpin::Pose<Fixed> before = pose;
  const kingpin::Target<Fixed> from = {Fixed(), Fixed()};
  CHECK_FALSE(tables::march_to_node(k, pose, pose, from, {to_fixed(400.0), Fixed()}));
  CHECK_FALSE(tables::march_to_node(k, pose, pose, from, {to_fixed(6.0), to_fixed(400.0)}));
  auto same = [](const kingpin::Vec3<Fixed>& a, const kingpin::Vec3<Fixed>& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  };
  CHECK(same(pose.ubj, before.ubj) && same(pose.lbj, before.lbj) && same(pose.tro, before.tro));
}

TEST(Tables, BadDomain) {
  const Linkage<Fixed> k = fixed_linkage(geometries::fs_front());
  static tables::CornerTables t{};
  tables::Domain d = front_domain();
  d.travel_max = d.travel_min;
  CHECK(tables::build_tables(k, d, t).status == tables::BuildStatus::bad_domain);
  d = front_domain();
  d.travel_min = to_fixed(10.0);
  d.travel_max = to_fixed(-10.0);
  CHECK(tables::build_tables(k, d, t).status == tables::BuildStatus::bad_domain);
  d = front_domain();
  d.rack_max = d.rack_min;
  CHECK(tables::build_tables(k, d, t).status == tables::BuildStatus::bad_domain);
  d = front_domain();
  d.rack_min = to_fixed(5.0);
  d.rack_max = to_fixed(-5.0);
  CHECK(tables::build_tables(k, d, t).status == tables::BuildStatus::bad_domain);
  // Not steered: the rack interval does not matter.
  d = front_domain();
  d.steered = false;
  d.rack_min = d.rack_max = Fixed();
  CHECK(tables::build_tables(k, d, t).status == tables::BuildStatus::ok);
}

TEST(Tables, UnreachableDomainNamesTheFailingNode) {
  const CornerGeometry<double> g = geometries::fs_front();
  const Linkage<Fixed> k = fixed_linkage(g);
  static tables::CornerTables t{};
  tables::Domain d = front_domain();
  d.travel_max = to_fixed(400.0);
  const tables::BuildResult r = tables::build_tables(k, d, t);
  CHECK(r.status == tables::BuildStatus::unreachable);
  const double step = 460.0 / tables::kTravelIntervals;  // nodes from -60 to 400
  const double failed = to_double(r.travel);
  // A node of the grid, and the first one beyond the fold (the oracle's
  // limit of travel at the failing node's rack).
  const double k_index = (failed + 60.0) / step;
  DOUBLES_EQUAL(round(k_index), k_index, 1e-6);
  const oracle::ExactOracle o(g);
  const double limit = oracle_limit(o, to_double(r.rack), 0.0, 400.0);
  CHECK(failed > limit);
  CHECK(failed - step < limit);
  CHECK_FALSE(o.solve(failed, to_double(r.rack)).solved);
  char buf[160];
  snprintf(buf, sizeof buf, "unreachable: failing node travel %.3f rack %.3f; oracle limit %.3f",
           failed, to_double(r.rack), limit);
  UT_PRINT(buf);
}

// build_tables.hpp: a domain bound beyond +-kMaxDomainMm is bad_domain,
// not a march out to an unreachable node.
TEST(Tables, DomainBeyondTheQ16RangeIsBadDomain) {
  const Linkage<Fixed> k = fixed_linkage(geometries::fs_front());
  static tables::CornerTables t{};
  tables::Domain d = front_domain();
  d.travel_max = to_fixed(40000.0);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::bad_domain),
              static_cast<int>(tables::build_tables(k, d, t).status));
  d = front_domain();
  d.rack_min = to_fixed(-40000.0);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::bad_domain),
              static_cast<int>(tables::build_tables(k, d, t).status));
}

// A nearly horizontal steering axis (UBJ 0.05 mm above LBJ) meets the
// ground tens of metres away: scrub and trail, or their slopes across the
// domain's edge times the node spacing, leave Q15.16 (|v| >= 32768) near
// design, and the build must say so and name a node where it happens.
TEST(Tables, ValueBeyondTheQ16RangeIsOutOfRange) {
  CornerGeometry<double> g = geometries::fs_front();
  g.points.at(kingpin::PointId::upper_ball_joint) = {-35, 115.05, -10};
  const Linkage<double> kd = double_linkage(g);
  const Linkage<Fixed> k = fixed_linkage(g);
  static tables::CornerTables t{};
  const tables::Domain d = {to_fixed(-1.0), to_fixed(1.0), to_fixed(-1.0), to_fixed(1.0), true};
  const tables::BuildResult r = tables::build_tables(k, d, t);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::out_of_range), static_cast<int>(r.status));
  bool is_node = false;
  for (int i = 0; i < tables::kTravelNodes; ++i)
    for (int j = 0; j < tables::kRackNodes; ++j)
      if (tables::node_travel(t, i) == r.travel && tables::node_rack(t, j) == r.rack)
        is_node = true;
  CHECK(is_node);
  const double travel = to_double(r.travel), rack = to_double(r.rack);
  const geometries::Solved s = geometries::solve_from_design(kd, travel, rack);
  CHECK(s.report.status == kingpin::SolveStatus::ok);
  // The slopes times the spacing, by central differences of the double engine.
  const double h = 1e-4;
  double slope = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double dt = axis == 0 ? h : 0.0, dr = axis == 0 ? 0.0 : h;
    const double step = axis == 0 ? to_double(t.travel_step) : to_double(t.rack_step);
    const geometries::Solved a = geometries::solve_from_design(kd, travel + dt, rack + dr);
    const geometries::Solved b = geometries::solve_from_design(kd, travel - dt, rack - dr);
    slope = fmax(slope,
                 step * fmax(fabs(a.c.scrub_mm - b.c.scrub_mm), fabs(a.c.trail_mm - b.c.trail_mm)) /
                     (2 * h));
  }
  CHECK(fmax(fmax(fabs(s.c.scrub_mm), fabs(s.c.trail_mm)), slope) >= 32768.0);
}

// The integer estimate is the B-spline interpolation of the stored
// coefficients to within its documented rounding, far below the Q16 quantisation
// (7.6e-6) and the interpolation error against the exact solver.
TEST(Tables, EstimateMatchesDoubleInterpolationOfTheStoredValues) {
  const int n = fixed_helpers::samples(20000, 2000);
  const double front = check_against_reference(front_tables(), n, 41);
  const double rear = check_against_reference(rear_tables(), n, 42);
  char buf[160];
  snprintf(buf, sizeof buf,
           "estimate vs double interpolation of the same values: front %.3g, rear %.3g", front,
           rear);
  UT_PRINT(buf);
  CHECK(front < 1e-6);
  CHECK(rear < 1e-6);
}

// Any table build_tables may produce (|coefficient| < 2^31 in Q16) is
// estimated without overflow: coefficients at the extremes, in patterns,
// still match the double reference (UBSan would also catch a signed
// overflow here).
TEST(Tables, ExtremeTableValuesDoNotOverflow) {
  static tables::CornerTables t;
  t = front_tables();
  fixed_helpers::Rng rng(7);
  for (int pattern = 0; pattern < 4; ++pattern) {
    for (int q = 0; q < tables::kQuantities; ++q)
      for (int j = 0; j < tables::kRackCoefficients; ++j)
        for (int i = 0; i < tables::kTravelCoefficients; ++i) {
          int32_t v = 0;
          switch (pattern) {
            case 0:
              v = ((i + j) % 2 == 0) ? INT32_MAX : INT32_MIN;
              break;  // checkerboard
            case 1:
              v = (i % 4 == 1 || i % 4 == 2) == (j % 4 == 1 || j % 4 == 2) ? INT32_MAX : INT32_MIN;
              break;
            case 2:
              v = static_cast<int32_t>(static_cast<uint32_t>(rng.next()));
              break;
            default:
              v = q % 2 == 0 ? INT32_MIN : INT32_MAX;
              break;  // constant
          }
          t.coefficients[q][j][i] = v;
        }
    check_against_reference(t, fixed_helpers::samples(3000, 300),
                            100 + static_cast<uint64_t>(pattern));
  }
}

// The kernel sums to exactly one: a constant table gives its value exactly,
// wherever it is read.
TEST(Tables, ConstantTableIsReproducedExactly) {
  static tables::CornerTables t;
  t = front_tables();
  const int32_t constants[] = {0, 1, -1, 65536 * 7 + 12345, -98765432, INT32_MAX, INT32_MIN};
  fixed_helpers::Rng rng(3);
  for (int32_t c : constants) {
    for (int q = 0; q < tables::kQuantities; ++q)
      for (int j = 0; j < tables::kRackCoefficients; ++j)
        for (int i = 0; i < tables::kTravelCoefficients; ++i) t.coefficients[q][j][i] = c;
    for (int n = 0; n < 500; ++n) {
      const Fixed travel = to_fixed(rng.uniform(-70.0, 70.0)),
                  rack = to_fixed(rng.uniform(-25.0, 25.0));
      const tables::Estimate e = tables::estimate(t, travel, rack);
      for (int q = 0; q < tables::kQuantities; ++q)
        CHECK(e.value[q].raw() == int64_t{c} * (int64_t{1} << (Fixed::kFractionBits - 16)));
    }
  }
}

// estimate_into() writes what estimate() returns, every member.
TEST(Tables, EstimateIntoMatchesEstimate) {
  fixed_helpers::Rng rng(11);
  for (int n = 0; n < 1000; ++n) {
    const Fixed travel = to_fixed(rng.uniform(-70.0, 70.0)),
                rack = to_fixed(rng.uniform(-25.0, 25.0));
    const tables::Estimate want = tables::estimate(front_tables(), travel, rack);
    tables::Estimate got;  // stale contents that must all be overwritten
    for (Fixed& v : got.value) v = Fixed::from_raw(-123456789);
    got.travel_clamped = !want.travel_clamped;
    got.rack_clamped = !want.rack_clamped;
    tables::estimate_into(front_tables(), travel, rack, got);
    for (int q = 0; q < tables::kQuantities; ++q) CHECK(got.value[q] == want.value[q]);
    CHECK(got.travel_clamped == want.travel_clamped);
    CHECK(got.rack_clamped == want.rack_clamped);
  }
}

namespace {

// The test set: the three examples and five corners built to span the
// class (tests/geometries/): a short steering arm (issue 12's failing
// corner), 25 deg of lock, large caster, a short tie rod with strong bump
// steer, +-80 mm of travel. Each with the domain its file gives.
const char* const kTestSet[] = {"examples/fs_front.toml",
                                "examples/road_front.toml",
                                "examples/fs_rear.toml",
                                "tests/geometries/road_short_arm.toml",
                                "tests/geometries/road_lock25.toml",
                                "tests/geometries/high_caster.toml",
                                "tests/geometries/short_tie_rod.toml",
                                "tests/geometries/long_travel.toml"};

kingpin::host::LoadedCorner test_geometry(const char* name) {
  return kingpin::host::load_geometry(std::string(KINGPIN_SOURCE_DIR) + "/" + name);
}

// Built once per geometry: 12.4 KiB each, static.
const tables::CornerTables& test_tables(int n, tables::BuildResult* result = nullptr) {
  static tables::CornerTables t[sizeof kTestSet / sizeof kTestSet[0]];
  static tables::BuildResult r[sizeof kTestSet / sizeof kTestSet[0]];
  static bool built[sizeof kTestSet / sizeof kTestSet[0]] = {};
  const size_t i = static_cast<size_t>(n);
  if (!built[i]) {
    const kingpin::host::LoadedCorner f = test_geometry(kTestSet[n]);
    r[i] = tables::build_tables(fixed_linkage(f.design.geometry),
                                kingpin::host::table_domain(f.design), t[i]);
    built[i] = true;
  }
  if (result != nullptr) *result = r[i];
  return t[i];
}

double share_of(const tables::Accuracy& a) {
  double s = 0.0;
  for (int q = 0; q < tables::kQuantities; ++q)
    s = fmax(s, to_double(a.error[q]) / (is_length(q) ? kLenTol : kAngleTol));
  return s;
}

}  // namespace

// Every geometry of the test set within the budget over its whole domain,
// 8 points per cell per axis (25,921 for a steered corner; 2 per cell in a
// sanitizer build), against the exact double solver.
TEST(Tables, TestSetHoldsTheBudgetOverItsWholeDomain) {
  const int per_cell = fixed_helpers::kSanitized ? 2 : 8;
  for (int n = 0; n < static_cast<int>(sizeof kTestSet / sizeof kTestSet[0]); ++n) {
    tables::BuildResult r = {};
    const tables::CornerTables& t = test_tables(n, &r);
    LONGS_EQUAL(static_cast<int>(tables::BuildStatus::ok), static_cast<int>(r.status));
    const Worsts w = check_dense(t, test_geometry(kTestSet[n]).design.geometry, per_cell);
    char buf[120];
    snprintf(buf, sizeof buf, "%s: %.0f%% of the budget: ", kTestSet[n], 100.0 * budget_share(w));
    UT_PRINT((buf + w.text()).c_str());
  }
}

// The build's own check (cell centres and outer edge mid-points, exact
// fixed-point solves) finds the test set's worst error: at least 90% of the
// largest share of the budget the dense check finds (half, at the
// fixed-point floor), and never more than is there (it measures real
// errors, at points the dense grid includes).
TEST(Tables, BuildCheckFindsTheWorstError) {
  for (int n = 0; n < static_cast<int>(sizeof kTestSet / sizeof kTestSet[0]); ++n) {
    tables::BuildResult r = {};
    const tables::CornerTables& t = test_tables(n, &r);
    const Worsts w = check_dense(t, test_geometry(kTestSet[n]).design.geometry,
                                 fixed_helpers::kSanitized ? 2 : 8);
    const double core = share_of(r.accuracy), dense = budget_share(w);
    char buf[160];
    snprintf(buf, sizeof buf, "%s: build check %.1f%%, dense %.1f%% of the budget (%d points)",
             kTestSet[n], 100.0 * core, 100.0 * dense, r.accuracy.points);
    UT_PRINT(buf);
    // At the fixed-point floor (a few % of the budget: rounding, not
    // interpolation) the worst point is anywhere; above it, in the check.
    CHECK(core >= (dense < 0.05 ? 0.5 : 0.9) * dense);
    CHECK(core <= dense * 1.0001 + 1e-3);
    LONGS_EQUAL(t.domain.steered ? 480 : 20, r.accuracy.points);
    LONGS_EQUAL(static_cast<long>(ceil(1000.0 * core - 1e-9)), t.budget_use_permille);
  }
}

// Where the domain reaches too close to the linkage's fold, the tables
// cannot meet the budget and the build says so, naming the worst error and
// where it is; the dense check confirms an error beyond the budget near it.
// The short steering arm folds at rack -26.2 mm: a domain to -24 mm misses,
// one to -23 mm still holds.
TEST(Tables, DomainNearTheFoldIsOverBudget) {
  const kingpin::host::LoadedCorner f = test_geometry("tests/geometries/road_short_arm.toml");
  const Linkage<Fixed> k = fixed_linkage(f.design.geometry);
  static tables::CornerTables t{};
  tables::Domain d = kingpin::host::table_domain(f.design);
  d.rack_min = to_fixed(-24.0);
  const tables::BuildResult r = tables::build_tables(k, d, t);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::over_budget), static_cast<int>(r.status));
  const int toe = tables::index_of(tables::Quantity::toe);
  LONGS_EQUAL(toe, r.accuracy.worst);
  const double err = to_double(r.accuracy.error[toe]);
  const double at_travel = to_double(r.accuracy.travel[toe]);
  const double at_rack = to_double(r.accuracy.rack[toe]);
  CHECK(err > kAngleTol);
  CHECK(at_rack < -22.0);  // in the last cell before the fold
  CHECK(t.budget_use_permille > 1000);
  // The exact solver there, independently of the build.
  Exact exact(f.design.geometry);
  double v[tables::kQuantities];
  exact.values(at_travel, at_rack, v);
  const tables::Estimate e = tables::estimate(t, to_fixed(at_travel), to_fixed(at_rack));
  const double measured = fabs(to_double(e.value[toe]) - v[toe]);
  DOUBLES_EQUAL(measured, err, 1e-5);
  char buf[160];
  snprintf(buf, sizeof buf, "rack to -24 mm: toe off by %.3g deg at travel %.2f, rack %.2f", err,
           at_travel, at_rack);
  UT_PRINT(buf);
  d.rack_min = to_fixed(-23.0);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::ok),
              static_cast<int>(tables::build_tables(k, d, t).status));
}

// --- a damper sensor -----------------------------------------------------------

namespace {

tables::Domain damper_domain() {
  tables::Domain d = front_domain();
  d.input = tables::TravelInput::damper;
  return d;
}

// The damper's length change from design at a pose of the double engine.
double damper_change(const Linkage<double>& k, double travel, double rack) {
  kingpin::Pose<double> p = kingpin::design_pose(k);
  CHECK(kingpin::march(k, p, {0.0, 0.0}, {travel, rack}).status == kingpin::SolveStatus::ok);
  return kingpin::damper_length(k, p) - kingpin::damper_length(k, kingpin::design_pose(k));
}

}  // namespace

// From the damper's exact length change the tables give the wheel travel
// (to 1e-3 mm) and the alignment (to the budget) over the whole domain the
// damper table spans; beyond it the reading is clamped to its edge.
TEST(Tables, DamperSensorGivesTheTravelAndTheBudget) {
  const CornerGeometry<double> g = geometries::fs_front();
  const Linkage<double> kd = double_linkage(g);
  static tables::CornerTables t{};
  const tables::BuildResult r = tables::build_tables(fixed_linkage(g), damper_domain(), t);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::ok), static_cast<int>(r.status));
  CHECK(r.accuracy.damper_points > 400);  // the points the damper table spans
  const double lo = to_double(t.damper.length_min), hi = to_double(t.damper.length_max);
  CHECK(lo < -45.0 && hi > 40.0);  // fs_front's damper: about -48 .. +45 mm over +-60 mm
  Exact exact(g);
  double worst_travel = 0.0, worst_share = 0.0;
  int used = 0;
  for (int i = 0; i <= 48; ++i)
    for (int j = 0; j <= 16; ++j) {
      const double travel = -60.0 + 2.5 * i, rack = -20.0 + 2.5 * j;
      const double length = damper_change(kd, travel, rack);
      if (length < lo || length > hi) continue;
      bool clamped = true;
      const Fixed t_est = tables::wheel_travel(t, to_fixed(length), to_fixed(rack), clamped);
      CHECK_FALSE(clamped);
      worst_travel = fmax(worst_travel, fabs(to_double(t_est) - travel));
      tables::Estimate e{};
      tables::estimate_reading_into(t, to_fixed(length), to_fixed(rack), e);
      double v[tables::kQuantities];
      exact.values(travel, rack, v);
      for (int q = 0; q < tables::kQuantities; ++q)
        worst_share = fmax(
            worst_share, fabs(to_double(e.value[q]) - v[q]) / (is_length(q) ? kLenTol : kAngleTol));
      ++used;
    }
  char buf[160];
  snprintf(buf, sizeof buf, "damper sensor: %d points, travel within %.2e mm, %.1f%% of the budget",
           used, worst_travel, 100.0 * worst_share);
  UT_PRINT(buf);
  CHECK(used > 700);
  CHECK(worst_travel < 1e-3);
  CHECK(worst_share <= 1.0);
  // Beyond the span: clamped, the edge's travel.
  bool clamped = false;
  const Fixed edge = tables::wheel_travel(t, t.damper.length_max, Fixed(), clamped);
  CHECK_FALSE(clamped);
  CHECK(tables::wheel_travel(t, to_fixed(hi + 5.0), Fixed(), clamped) == edge);
  CHECK(clamped);
  tables::Estimate e{};
  tables::estimate_reading_into(t, to_fixed(lo - 5.0), Fixed(), e);
  CHECK(e.travel_clamped);
  // A wheel-travel sensor's reading is the travel itself.
  CHECK(tables::wheel_travel(front_tables(), to_fixed(12.5), Fixed(), clamped) == to_fixed(12.5));
  CHECK_FALSE(clamped);
}

// A damper whose length does not change one way with the travel cannot
// stand for it: laid across the arm point's path at design (its chassis
// mount 300 mm away square to the arm point's motion there), it is
// shortest near design and longer either way. Refused where it stops
// changing fast enough: on the first damper line (rack_min), at the node
// starting the first cell going up in travel in whose middle the length's
// rate (the double engine's, by central differences) has risen past
// -kMinDamperRatePerMille / 1000 (it falls at first) -- not at the
// domain's corner.
TEST(Tables, DamperThatIsNotMonotonicIsRefusedWhereItTurns) {
  CornerGeometry<double> g = geometries::fs_front();
  {
    const Linkage<double> k0 = double_linkage(g);
    kingpin::Pose<double> up = kingpin::design_pose(k0), down = up;
    CHECK(kingpin::march(k0, up, {0.0, 0.0}, {0.5, 0.0}).status == kingpin::SolveStatus::ok);
    CHECK(kingpin::march(k0, down, {0.0, 0.0}, {-0.5, 0.0}).status == kingpin::SolveStatus::ok);
    const kingpin::Vec3<double> path =
        kingpin::damper_arm_point(k0, up) - kingpin::damper_arm_point(k0, down);
    const kingpin::Vec3<double> across = kingpin::cross(path, kingpin::Vec3<double>{0.0, 0.0, 1.0});
    g.points.at(kingpin::PointId::damper_chassis) =
        g.points.at(kingpin::PointId::damper_arm_point) +
        (300.0 / sqrt(kingpin::norm2(across))) * across;
  }
  const Linkage<double> kd = double_linkage(g);
  CHECK(damper_change(kd, -40.0, 0.0) > 0.0);  // longer at both ends: not monotonic
  CHECK(damper_change(kd, 40.0, 0.0) > 0.0);
  static tables::CornerTables t{};
  const tables::BuildResult r = tables::build_tables(fixed_linkage(g), damper_domain(), t);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::damper_not_monotonic),
              static_cast<int>(r.status));
  const double rack = to_double(r.rack), travel = to_double(r.travel),
               step = to_double(t.travel_step);
  DOUBLES_EQUAL(-20.0, rack, 0.0);
  auto rate = [&](double at) {
    return (damper_change(kd, at + 0.01, rack) - damper_change(kd, at - 0.01, rack)) / 0.02;
  };
  const double limit = -tables::kMinDamperRatePerMille / 1000.0;
  CHECK(rate(-60.0) < limit);  // falling at first
  CHECK(travel > -60.0 + step);
  // The table's rate is the spline's: to within 10% of the limit, the exact.
  CHECK(rate(travel + step / 2) > 1.1 * limit);  // no longer falling fast enough here
  CHECK(rate(travel - step / 2) < 0.9 * limit);  // a cell before, still falling
}

// A damper sensor on a corner without a damper: its own status, not a
// damper that is not monotonic; configure() passes it on.
TEST(Tables, DamperSensorWithoutADamperIsNoDamper) {
  CornerGeometry<double> g = geometries::fs_front();
  g.has_damper = false;
  static tables::CornerTables t{};
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::no_damper),
              static_cast<int>(tables::build_tables(fixed_linkage(g), damper_domain(), t).status));
  LONGS_EQUAL(static_cast<int>(kingpin::module::ConfigureStatus::no_damper),
              static_cast<int>(kingpin::module::configure(to_fixed(g), damper_domain(), t).status));
}

// --- the damper table's own pass (tables::solve_damper) on lengths made up
// --- to fail it, so that where it fails is known in closed form

namespace {

// Steered tables over travel +-range, rack +-20 mm, whose damper lines
// (rack node 2 (r - 1) for line r) hold the length change `length(r,
// travel)`, linear in travel with `rate`: the nodes' values and the end
// slopes times the spacing, as pass 1 stores them.
template <typename Length>
void made_up_lengths(tables::CornerTables& t, double range, double rate, Length length) {
  t = {};
  t.domain = {to_fixed(-range),           to_fixed(range), to_fixed(-20.0), to_fixed(20.0), true,
              tables::TravelInput::damper};
  t.travel_step = to_fixed(2 * range / tables::kTravelIntervals);
  t.inv_travel_step = Fixed::from_int(1) / t.travel_step;
  t.rack_step = to_fixed(40.0 / tables::kRackIntervals);
  t.inv_rack_step = Fixed::from_int(1) / t.rack_step;
  const double step = to_double(t.travel_step);
  auto q16 = [](double v) { return static_cast<int32_t>(lround(v * 65536.0)); };
  for (int r = 1; r <= tables::kDamperRackIntervals + 1; ++r) {
    int32_t* row = t.damper.coefficients[r];
    for (int i = 0; i < tables::kTravelNodes; ++i) row[i + 1] = q16(length(r, -range + step * i));
    row[0] = row[tables::kTravelCoefficients - 1] = q16(rate * step);
  }
}

}  // namespace

// Linear lengths: the clamped spline is the line, and its B-spline
// coefficients are its values at the nodes extended one step beyond each
// edge. On line 4 (rack -8) the value one step beyond travel_max,
// 30700 + 100 x 21 = 32800, leaves Q15.16 though every node's fits
// (32700 at most): out_of_range at that line's node at travel_max.
TEST(Tables, DamperLengthCoefficientBeyondTheQ16RangeIsOutOfRangeWhereItIs) {
  static tables::CornerTables t{};
  made_up_lengths(t, 60.0, 100.0 / 6.0, [](int r, double travel) {
    return (r == 4 ? 30700.0 : 0.0) + 100.0 * (travel + 60.0) / 6.0;
  });
  kingpin::Target<Fixed> failed = {};
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::out_of_range),
              static_cast<int>(tables::solve_damper(t, failed)));
  DOUBLES_EQUAL(60.0, to_double(failed.travel), 0.0);
  DOUBLES_EQUAL(-8.0, to_double(failed.rack), 0.0);
}

// Lines alternating between length = travel - 5000 (odd lines, from rack
// -20) and travel + 5000, travel +-10000 mm: they share the lengths
// -5000..5000, which line 1 reaches at travel 0..10000 and line 2 at
// -10000..0. The inverse's coefficients along the rack then alternate by
// 10000 mm, and the rack end slope from them, at the first length node,
// (-11 x 0 + 18 x -10000 - 9 x 0 + 2 x -10000) / 6 = -33333 (the travel
// slope's 500 mm, in every line alike, cancels), leaves Q15.16:
// out_of_range at line 1's travel there, 0 to within one length step's
// travel, 500 mm (not the domain's corner, -10000).
TEST(Tables, DamperTableBeyondTheQ16RangeAlongTheRackIsOutOfRangeWhereItIs) {
  static tables::CornerTables t{};
  made_up_lengths(t, 10000.0, 1.0,
                  [](int r, double travel) { return travel + (r % 2 == 1 ? -5000.0 : 5000.0); });
  kingpin::Target<Fixed> failed = {};
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::out_of_range),
              static_cast<int>(tables::solve_damper(t, failed)));
  DOUBLES_EQUAL(-5000.0, to_double(t.damper.length_min), 1e-3);
  DOUBLES_EQUAL(0.0, to_double(failed.travel), 500.0);
  DOUBLES_EQUAL(-20.0, to_double(failed.rack), 0.0);
}

// Line 2 (rack -16) 200 mm longer than line 1 all along, which changes
// 100 mm over the travel: no length change both reach, so the damper
// cannot stand for the travel there; named at line 2's short end.
TEST(Tables, DamperLinesWithoutACommonSpanAreRefusedAtTheLineThatLeavesIt) {
  static tables::CornerTables t{};
  made_up_lengths(t, 60.0, 100.0 / 120.0, [](int r, double travel) {
    return (r == 2 ? 200.0 : 0.0) + 100.0 * travel / 120.0;
  });
  kingpin::Target<Fixed> failed = {};
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::damper_not_monotonic),
              static_cast<int>(tables::solve_damper(t, failed)));
  DOUBLES_EQUAL(-60.0, to_double(failed.travel), 0.0);
  DOUBLES_EQUAL(-16.0, to_double(failed.rack), 0.0);
}

// --- the coefficients' pass (tables::solve_coefficients) on node values
// --- made up so that where it fails is known in closed form

namespace {

// Tables over travel +-60 mm (and rack +-20 mm when steered) whose nodes
// all hold 0 but one quantity's node (i0, j0), which holds `spike`; every
// edge slope 0. The interpolating cubic B-spline's coefficients solve
// (c[k-1] + 4 c[k] + c[k+1]) / 6 = y[k]: for a lone spike far from the
// ends, c = spike x 6 / (4 - 2 (2 - sqrt 3)) = 1.732 spike at its node and
// no more than 0.47 spike elsewhere.
void made_up_spike(tables::CornerTables& t, bool steered, int quantity, int i0, int j0,
                   double spike) {
  t = {};
  t.domain = {to_fixed(-60.0), to_fixed(60.0), to_fixed(-20.0),
              to_fixed(20.0),  steered,        tables::TravelInput::wheel_travel};
  t.travel_step = to_fixed(120.0 / tables::kTravelIntervals);
  t.inv_travel_step = Fixed::from_int(1) / t.travel_step;
  t.rack_step = steered ? to_fixed(40.0 / tables::kRackIntervals) : Fixed::from_int(1);
  t.inv_rack_step = Fixed::from_int(1) / t.rack_step;
  t.coefficients[quantity][j0 + 1][i0 + 1] = static_cast<int32_t>(lround(spike * 65536.0));
}

}  // namespace

// Steered, the travel lines' pass makes the spike's row 1.732 spike at its
// node, and the rack columns' pass 1.732 x that = 3 spike: 10000 fits
// (30000); 12000 leaves Q15.16 (32768) in the rack pass (36000, the travel
// pass's 20785 fitting), 20000 already in the travel pass (34641). Either
// way out_of_range at the spike's node (travel -60 + 7 x 6, rack -20 +
// 12 x 2), not at the domain's corner.
TEST(Tables, CoefficientBeyondTheQ16RangeIsOutOfRangeAtItsNode) {
  static tables::CornerTables t{};
  kingpin::Target<Fixed> failed = {};
  made_up_spike(t, true, 3, 7, 12, 10000.0);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::ok),
              static_cast<int>(tables::solve_coefficients(t, failed)));
  for (double spike : {12000.0, 20000.0}) {
    made_up_spike(t, true, 3, 7, 12, spike);
    failed = {};
    LONGS_EQUAL(static_cast<int>(tables::BuildStatus::out_of_range),
                static_cast<int>(tables::solve_coefficients(t, failed)));
    DOUBLES_EQUAL(-18.0, to_double(failed.travel), 0.0);
    DOUBLES_EQUAL(4.0, to_double(failed.rack), 0.0);
  }
}

// Not steered: one line (row 1), then copied; the rack reported is 0.
TEST(Tables, UnsteeredCoefficientBeyondTheQ16RangeIsOutOfRangeAtItsNode) {
  static tables::CornerTables t{};
  kingpin::Target<Fixed> failed = {to_fixed(1.0), to_fixed(1.0)};
  made_up_spike(t, false, 5, 13, 0, 20000.0);
  LONGS_EQUAL(static_cast<int>(tables::BuildStatus::out_of_range),
              static_cast<int>(tables::solve_coefficients(t, failed)));
  DOUBLES_EQUAL(18.0, to_double(failed.travel), 0.0);
  DOUBLES_EQUAL(0.0, to_double(failed.rack), 0.0);
}
