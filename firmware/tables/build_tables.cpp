#include "tables/build_tables.hpp"

#include <cstddef>

#include "kinematics/alignment_rate.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/pose_rates.hpp"
#include "kinematics/solver.hpp"

namespace kingpin::tables {
namespace {

constexpr int kShift = Fixed::kFractionBits - kValueFractionBits;
constexpr int64_t kLimit = int64_t{1} << 31;

// Q39.24 -> Q15.16, rounded; false when it does not fit.
bool to_table(Fixed v, int32_t& out) {
  const int64_t raw = v.raw();
  const int64_t half = int64_t{1} << (kShift - 1);
  const int64_t q = raw >= 0 ? (raw + half) >> kShift : -((-raw + half) >> kShift);
  if (q >= kLimit || q < -kLimit) return false;
  out = static_cast<int32_t>(q);
  return true;
}

// v - less (Q39.24, both within the coordinate range: no overflow) -> the
// contact table's Q7 int16, rounded; false when it does not fit.
bool to_contact(Fixed v, Fixed less, int16_t& out) {
  constexpr int kDrop = Fixed::kFractionBits - kContactFractionBits;
  const int64_t raw = v.raw() - less.raw();
  const int64_t half = int64_t{1} << (kDrop - 1);
  const int64_t q = raw >= 0 ? (raw + half) >> kDrop : -((-raw + half) >> kDrop);
  if (q > INT16_MAX || q < -INT16_MAX) return false;
  out = static_cast<int16_t>(q);
  return true;
}

Fixed from_table(int32_t v) { return Fixed::from_raw(int64_t{v} * (int64_t{1} << kShift)); }

void values_of(const Alignment<Fixed>& a, Fixed (&v)[kQuantities]) {
  v[index_of(Quantity::camber)] = a.camber_deg;
  v[index_of(Quantity::toe)] = a.toe_deg;
  v[index_of(Quantity::caster)] = a.caster_deg;
  v[index_of(Quantity::kpi)] = a.kpi_deg;
  v[index_of(Quantity::scrub)] = a.scrub_mm;
  v[index_of(Quantity::trail)] = a.trail_mm;
}

// The last points solved along one line of a grid (the spine, or one pass
// out along the rack), which are (nearly) equally spaced: from them, where
// the next point's pose probably is.
class Line {
 public:
  explicit Line(const Pose<Fixed>& start) : pose_{start, start, start} {}
  const Pose<Fixed>& last() const { return pose_[0]; }
  // A point of the line is solved: it becomes last().
  void push(const Pose<Fixed>& p) {
    pose_[2] = pose_[1];
    pose_[1] = pose_[0];
    pose_[0] = p;
    if (nodes_ < 3) ++nodes_;
  }
  bool can_predict() const { return nodes_ >= 2; }
  // The next point's pose extrapolated from the last three (a parabola; a
  // line from two): an error of third order in the spacing, so one or two
  // chord steps close it.
  Pose<Fixed> predicted() const {
    return {predict(&Pose<Fixed>::ubj), predict(&Pose<Fixed>::lbj), predict(&Pose<Fixed>::tro)};
  }

 private:
  Vec3<Fixed> predict(Vec3<Fixed> Pose<Fixed>::*point) const {
    const Vec3<Fixed>& a = pose_[0].*point;  // newest
    const Vec3<Fixed>& b = pose_[1].*point;
    const Vec3<Fixed>& c = pose_[2].*point;
    const Vec3<Fixed> d = a - b;
    if (nodes_ < 3) return a + d;        // 2a - b
    const Vec3<Fixed> step = d + d + d;  // 3a - 3b + c
    return step + c;
  }

  Pose<Fixed> pose_[3];  // newest first
  int nodes_ = 0;        // points pushed, up to 3
};

// Solves the point at `at` from the line's last pose, solved at `from`.
bool solve_along(const Linkage<Fixed>& k, Line& line, const Target<Fixed>& from,
                 const Target<Fixed>& at) {
  Pose<Fixed> pose = line.last();
  if (!march_to_node(k, pose, line.can_predict() ? line.predicted() : pose, from, at)) return false;
  line.push(pose);
  return true;
}

// Visits every point of `grid` with its solved pose: along travel at rack 0
// (the spine), then from each spine point out along its line of the grid,
// ascending through the points at rack >= 0 and descending through the
// rest. A grid has lines(), travel(i), points(i) and rack(i, j), ascending
// in j; visit(i, j, pose, at) returns ok to go on.
template <typename Grid, typename Visit>
BuildStatus walk(const Linkage<Fixed>& k, const Grid& grid, Visit& visit, Target<Fixed>& failed) {
  Line spine(design_pose(k));
  Target<Fixed> spine_at = {Fixed(), Fixed()};
  for (int i = 0; i < grid.lines(); ++i) {
    const Target<Fixed> on_spine = {grid.travel(i), Fixed()};
    if (!solve_along(k, spine, spine_at, on_spine)) {
      failed = on_spine;
      return BuildStatus::unreachable;
    }
    spine_at = on_spine;
    const int n = grid.points(i);
    int first_up = 0;  // the first point at rack >= 0
    while (first_up < n && grid.rack(i, first_up) < Fixed()) ++first_up;
    for (int pass = 0; pass < 2; ++pass) {
      Line line(spine.last());
      Target<Fixed> from = spine_at;
      const int begin = pass == 0 ? first_up : first_up - 1;
      const int end = pass == 0 ? n : -1;
      const int step = pass == 0 ? 1 : -1;
      for (int j = begin; j != end; j += step) {
        const Target<Fixed> at = {grid.travel(i), grid.rack(i, j)};
        if (!solve_along(k, line, from, at)) {
          failed = at;
          return BuildStatus::unreachable;
        }
        from = at;
        const BuildStatus s = visit(i, j, line.last(), at);
        if (s != BuildStatus::ok) {
          failed = at;
          return s;
        }
      }
    }
  }
  return BuildStatus::ok;
}

// The points of a pass: the nodes (kTravelNodes x kRackNodes, or one row at
// rack 0 when not steered), or the check points: every cell's centre and
// the middle of every outer side of the edge cells. Check line 0 and the
// last are the travel edges (at the rack mid-points); the lines between
// are the travel mid-points, each with the rack edges and mid-points. A
// rear corner: the travel mid-points. (One type for both, so walk() is
// instantiated once: flash.)
struct Grid {
  const CornerTables& t;
  bool check;
  Fixed travel_mid(int i) const { return node_travel(t, i) + half(t.travel_step); }
  Fixed rack_mid(int j) const { return node_rack(t, j) + half(t.rack_step); }
  bool edge(int i) const { return i == 0 || i == kTravelIntervals + 1; }
  int lines() const {
    if (!check) return kTravelNodes;
    return t.domain.steered ? kTravelIntervals + 2 : kTravelIntervals;
  }
  Fixed travel(int i) const {
    if (!check) return node_travel(t, i);
    if (!t.domain.steered) return travel_mid(i);
    return i == 0
               ? node_travel(t, 0)
               : (i == kTravelIntervals + 1 ? node_travel(t, kTravelIntervals) : travel_mid(i - 1));
  }
  int points(int i) const {
    if (!t.domain.steered) return 1;
    if (!check) return kRackNodes;
    return edge(i) ? kRackIntervals : kRackIntervals + 2;
  }
  Fixed rack(int i, int j) const {
    if (!t.domain.steered) return Fixed();
    if (!check) return node_rack(t, j);
    if (edge(i)) return rack_mid(j);
    return j == 0 ? node_rack(t, 0)
                  : (j == kRackIntervals + 1 ? node_rack(t, kRackIntervals) : rack_mid(j - 1));
  }
};

void slopes_of(const Linkage<Fixed>& k, const Pose<Fixed>& p, const Pose<Fixed>& rate,
               Fixed (&out)[kQuantities]) {
  const AlignmentRate<Fixed> r = alignment_rate(k, p, rate);
  out[index_of(Quantity::camber)] = r.camber_deg;
  out[index_of(Quantity::toe)] = r.toe_deg;
  out[index_of(Quantity::caster)] = r.caster_deg;
  out[index_of(Quantity::kpi)] = r.kpi_deg;
  out[index_of(Quantity::scrub)] = r.scrub_mm;
  out[index_of(Quantity::trail)] = r.trail_mm;
}

// Pass 1: stores each node's values, and at the domain's edges the slopes
// across them times the node spacing, where the spline solve (pass 2)
// expects them: coefficient slot [j + 1][i + 1] holds node (i, j), column 0
// and the last the travel slopes, row 0 and the last the rack slopes.
//
// A damper sensor: the nodes of every other rack line (row j / 2 + 1 of the
// damper table) also store the damper's length change from design, and at
// the travel edges its slope times the spacing, for pass 3.
struct NodeVisit {
  const Linkage<Fixed>& k;
  CornerTables& t;
  Fixed design_length;  // the damper's, for a damper sensor
  BuildStatus operator()(int i, int j, const Pose<Fixed>& pose, const Target<Fixed>& at) {
    const int row = j + 1, col = i + 1;
    Fixed v[kQuantities];
    const Alignment<Fixed> a = alignment(k, pose);
    values_of(a, v);
    for (int q = 0; q < kQuantities; ++q)
      if (!to_table(v[q], t.coefficients[q][row][col])) return BuildStatus::out_of_range;
    if (i % 2 == 0 && j % 2 == 0) {
      const Vec3<Fixed>& cp = a.contact_point;
      const Fixed xyz[3] = {cp.x, cp.y, cp.z};
      for (int q = 0; q < 3; ++q)
        if (!to_contact(xyz[q], q == 1 ? at.travel : Fixed(), t.contact.node[q][j / 2][i / 2]))
          return BuildStatus::out_of_range;
    }
    const bool damper_row = t.domain.input == TravelInput::damper && j % 2 == 0;
    int32_t* const lengths = damper_row ? t.damper.coefficients[j / 2 + 1] : nullptr;
    if (damper_row && !to_table(damper_length(k, pose) - design_length, lengths[col]))
      return BuildStatus::out_of_range;
    const bool travel_edge = i == 0 || i == kTravelIntervals;
    const bool rack_edge = t.domain.steered && (j == 0 || j == kRackIntervals);
    if (!travel_edge && !rack_edge) return BuildStatus::ok;
    Pose<Fixed> per_travel = {};
    Pose<Fixed> per_rack = {};
    if (!pose_rates(k, pose, at.rack, per_travel, rack_edge ? &per_rack : nullptr))
      return BuildStatus::unreachable;
    if (travel_edge) {
      slopes_of(k, pose, per_travel, v);
      const int slot = i == 0 ? 0 : kTravelCoefficients - 1;
      for (int q = 0; q < kQuantities; ++q)
        if (!to_table(v[q] * t.travel_step, t.coefficients[q][row][slot]))
          return BuildStatus::out_of_range;
      if (damper_row && !to_table(damper_rate(k, pose, per_travel) * t.travel_step, lengths[slot]))
        return BuildStatus::out_of_range;
    }
    if (rack_edge) {
      slopes_of(k, pose, per_rack, v);
      const int slot = j == 0 ? 0 : kRackCoefficients - 1;
      for (int q = 0; q < kQuantities; ++q)
        if (!to_table(v[q] * t.rack_step, t.coefficients[q][slot][col]))
          return BuildStatus::out_of_range;
    }
    return BuildStatus::ok;
  }
};

// The clamped cubic spline's tridiagonal system for N intervals, times 6:
//   4 c0 + 2 c1 = 6 y0 + 2 s0,   c(i-1) + 4 ci + c(i+1) = 6 yi,
//   2 c(N-1) + 4 cN = 6 yN - 2 sN
// (s the end slopes times the spacing; c(-1) = c1 - 2 s0 and c(N+1) =
// c(N-1) + 2 sN eliminated), factored once at compile time for the Thomas
// algorithm: each row's reciprocal pivot and its multiplier of the next.
template <int N>
struct SplineSolve {
  Fixed inverse_pivot[static_cast<unsigned>(N + 1)];
  Fixed upper[static_cast<unsigned>(N + 1)];  // the pivot row's super-diagonal over its pivot
};

template <int N>
constexpr SplineSolve<N> spline_solve() {
  SplineSolve<N> s = {};
  const Fixed four = Fixed::from_int(4);
  const Fixed one = Fixed::from_int(1);
  s.inverse_pivot[0] = one / four;
  s.upper[0] = Fixed::from_int(2) * s.inverse_pivot[0];
  for (int i = 1; i <= N; ++i) {
    const Fixed sub = Fixed::from_int(i == N ? 2 : 1);
    s.inverse_pivot[i] = one / (four - sub * s.upper[i - 1]);
    s.upper[i] = i == N ? Fixed() : s.inverse_pivot[i];
  }
  return s;
}

constexpr SplineSolve<kTravelIntervals> kTravelSolve = spline_solve<kTravelIntervals>();
constexpr SplineSolve<kRackIntervals> kRackSolve = spline_solve<kRackIntervals>();
constexpr SplineSolve<kDamperRackIntervals> kDamperRackSolve = spline_solve<kDamperRackIntervals>();

// One line of coefficients in place, `stride` apart: on entry slot 0 holds
// s0, slots 1..N+1 the values, slot N+2 sN; on return the N+3 B-spline
// coefficients, and -1. When one does not fit Q15.16: the first such slot
// (N + 2, then 0 .. N + 1), its node's value (node_of()) still in the line.
template <int N>
int spline_line(int32_t* line, int stride, const SplineSolve<N>& solve) {
  auto at = [&](int slot) -> int32_t& { return line[static_cast<ptrdiff_t>(slot) * stride]; };
  const Fixed six = Fixed::from_int(6);
  const Fixed s0 = from_table(at(0)), sn = from_table(at(N + 2));
  Fixed c[static_cast<unsigned>(N + 3)];  // slot k's coefficient; c[i + 1] the system's i
  for (int i = 0; i <= N; ++i) {
    Fixed rhs = six * from_table(at(i + 1));
    if (i == 0) rhs = rhs + (s0 + s0);
    if (i == N) rhs = rhs - (sn + sn);
    if (i > 0) rhs = rhs - Fixed::from_int(i == N ? 2 : 1) * c[i];
    c[i + 1] = rhs * solve.inverse_pivot[i];
  }
  for (int i = N - 1; i >= 0; --i) c[i + 1] = c[i + 1] - solve.upper[i] * c[i + 2];
  c[0] = c[2] - (s0 + s0);
  c[N + 2] = c[N] + (sn + sn);
  for (int k = 0; k <= N + 2; ++k) {  // N + 2, then 0 .. N + 1
    const int slot = k == 0 ? N + 2 : k - 1;
    if (!to_table(c[slot], at(slot))) return slot;
  }
  return -1;
}

// The node a coefficient slot of a line of N intervals belongs to (slot
// k: node k - 1), the two beyond the ends to the end nodes.
int node_of(int slot, int n) { return slot < 1 ? 0 : (slot > n + 1 ? n : slot - 1); }

// A slope times the spacing from four equally spaced values y0, y1, y2,
// y3 (stride apart), y0 at the end: the one-sided third-order difference
// (-11 y0 + 18 y1 - 9 y2 + 2 y3) / 6; stride -1 walks back from the far end,
// where the sign turns. Within Q15.16 for values that are.
Fixed end_slope(const int32_t* y0, int stride) {
  const Fixed d = Fixed::from_int(-11) * from_table(y0[0]) +
                  Fixed::from_int(18) * from_table(y0[stride]) -
                  Fixed::from_int(9) * from_table(y0[ptrdiff_t{2} * stride]) +
                  Fixed::from_int(2) * from_table(y0[ptrdiff_t{3} * stride]);
  const Fixed slope = d / Fixed::from_int(6);
  return stride < 0 ? -slope : slope;
}

// The rack slopes' own slopes along travel at the domain's four corners,
// times both spacings (the spline solve of rows 0 and last needs them): a
// one-sided third-order difference of the rack slopes along the edge.
void corner_slopes(int32_t (&c)[kRackCoefficients][kTravelCoefficients]) {
  const int rows[2] = {0, kRackCoefficients - 1};
  for (int row : rows) {
    // Within Q15.16: a difference of four slopes that each fit, over 6.
    to_table(end_slope(&c[row][1], 1), c[row][0]);
    to_table(end_slope(&c[row][kTravelCoefficients - 2], -1), c[row][kTravelCoefficients - 1]);
  }
}

}  // namespace

// Pass 2 (declared in the header for its tests).
BuildStatus solve_coefficients(CornerTables& t, Target<Fixed>& failed) {
  const bool steered = t.domain.steered;
  // Slot `travel_slot` of row `rack_slot`, as the node it belongs to.
  auto at = [&](int travel_slot, int rack_slot) {
    failed = {node_travel(t, node_of(travel_slot, kTravelIntervals)),
              steered ? node_rack(t, node_of(rack_slot, kRackIntervals)) : Fixed()};
    return BuildStatus::out_of_range;
  };
  for (int q = 0; q < kQuantities; ++q) {
    int32_t(&c)[kRackCoefficients][kTravelCoefficients] = t.coefficients[q];
    if (!steered) {  // one row, then every row alike
      const int slot = spline_line(c[1], 1, kTravelSolve);
      if (slot >= 0) return at(slot, 1);
      for (int j = 0; j < kRackCoefficients; ++j)
        if (j != 1)
          for (int i = 0; i < kTravelCoefficients; ++i) c[j][i] = c[1][i];
      continue;
    }
    corner_slopes(c);
    for (int j = 0; j < kRackCoefficients; ++j) {
      const int slot = spline_line(c[j], 1, kTravelSolve);
      if (slot >= 0) return at(slot, j);
    }
    for (int i = 0; i < kTravelCoefficients; ++i) {
      const int slot = spline_line(&c[0][i], kTravelCoefficients, kRackSolve);
      if (slot >= 0) return at(i, slot);
    }
  }
  return BuildStatus::ok;
}

namespace {

// A fraction in [0, 1] as spline_point() takes it (Q30).
uint32_t q30(Fixed f) { return static_cast<uint32_t>(f.raw() << (30 - Fixed::kFractionBits)); }

// The value of a line of B-spline coefficients at its node m.
Fixed node_value(const int32_t* c, int m) {
  return (from_table(c[m]) + Fixed::from_int(4) * from_table(c[m + 1]) + from_table(c[m + 2])) /
         Fixed::from_int(6);
}

}  // namespace

BuildStatus solve_damper(CornerTables& t, Target<Fixed>& failed) {
  DamperTable& d = t.damper;
  const int rows = t.domain.steered ? kDamperRackIntervals + 1 : 1;
  constexpr int n = kTravelIntervals;
  // Row r lies on rack node 2 (r - 1).
  auto rack_of = [&](int r) { return t.domain.steered ? node_rack(t, 2 * (r - 1)) : Fixed(); };
  // The length along travel, per rack line: spline, then check it rises
  // (or falls) at kMinDamperRatePerMille or more everywhere: the spline's
  // derivative is a quadratic B-spline of the coefficients' differences
  // over the spacing, so a bound on every difference bounds it. The
  // difference of coefficients i and i + 1 belongs to the middle of cell
  // i - 1: named by the node it starts at (the end ones, by the edges).
  const Fixed min_step = Fixed::from_ratio(kMinDamperRatePerMille, 1000) * t.travel_step;
  Fixed low = Fixed(), high = Fixed();
  int direction = 0;
  for (int r = 1; r <= rows; ++r) {
    int32_t* const c = d.coefficients[r];
    const int slot = spline_line(c, 1, kTravelSolve);
    if (slot >= 0) {
      failed = {node_travel(t, node_of(slot, n)), rack_of(r)};
      return BuildStatus::out_of_range;
    }
    for (int i = 0; i + 1 < kTravelCoefficients; ++i) {
      const Fixed step = from_table(c[i + 1]) - from_table(c[i]);
      const int dir = step > Fixed() ? 1 : -1;
      if (direction == 0) direction = dir;
      if (dir != direction || !((step < Fixed() ? -step : step) >= min_step)) {
        failed = {node_travel(t, node_of(i, n)), rack_of(r)};
        return BuildStatus::damper_not_monotonic;
      }
    }
    // Its ends: the length at the domain's travel edges. The lengths every
    // line reaches, [low, high], must not be empty: where it becomes so,
    // this line's end beyond the others'.
    const Fixed first = node_value(c, 0), last = node_value(c, n);
    const Fixed lo = direction > 0 ? first : last, hi = direction > 0 ? last : first;
    if (r == 1 || lo > low) low = lo;
    if (r == 1 || hi < high) high = hi;
    if (!(low < high)) {
      const bool low_end = low == lo;  // this line lies above the others
      failed = {low_end == (direction > 0) ? t.domain.travel_min : t.domain.travel_max, rack_of(r)};
      return BuildStatus::damper_not_monotonic;
    }
  }
  d.length_min = low;
  d.length_max = high;
  d.length_step = (high - low) / Fixed::from_int(kDamperIntervals);
  d.inv_length_step = Fixed::from_int(1) / d.length_step;
  d.rack_step = t.domain.steered ? (t.domain.rack_max - t.domain.rack_min) /
                                       Fixed::from_int(kDamperRackIntervals)
                                 : Fixed::from_int(1);
  d.inv_rack_step = Fixed::from_int(1) / d.rack_step;
  // Invert each line: the travel at each length node, by Newton's method on
  // the cubic of the cell that holds it (monotonic, nearly straight: five
  // steps from the chord's guess reach the rounding), and at the two ends
  // the travel's slope, 1 / the length's, times the length spacing.
  for (int r = 1; r <= rows; ++r) {
    int32_t* const row = d.coefficients[r];
    int32_t c[kTravelCoefficients];  // the length's coefficients: row is overwritten
    for (int i = 0; i < kTravelCoefficients; ++i) c[i] = row[i];
    const uint32_t end_of_cell = uint32_t{1} << 30;
    int cell = 0;
    for (int step = 0; step <= kDamperIntervals; ++step) {
      // The length nodes in the order the travel meets them.
      const int m = direction > 0 ? step : kDamperIntervals - step;
      const Fixed target = m == kDamperIntervals ? high : low + Fixed::from_int(m) * d.length_step;
      // The cell whose far end has not passed the target (bounded: n cells).
      while (cell < n - 1 &&
             (spline_point(c, cell, end_of_cell).value - target) * Fixed::from_int(direction) <
                 Fixed())
        ++cell;
      const Fixed start = spline_point(c, cell, 0).value;
      const Fixed end = spline_point(c, cell, end_of_cell).value;
      Fixed f = (target - start) / (end - start);
      for (int it = 0; it < 5; ++it) {
        if (f < Fixed()) f = Fixed();
        if (f > Fixed::from_int(1)) f = Fixed::from_int(1);
        const LinePoint guess = spline_point(c, cell, q30(f));
        f = f - (guess.value - target) / guess.slope;
      }
      if (f < Fixed()) f = Fixed();
      if (f > Fixed::from_int(1)) f = Fixed::from_int(1);
      const LinePoint p = spline_point(c, cell, q30(f));
      const Fixed travel = t.domain.travel_min + (Fixed::from_int(cell) + f) * t.travel_step;
      failed.travel = travel;
      if (!to_table(travel, row[m + 1]) ||
          ((m == 0 || m == kDamperIntervals) &&  // d travel / d length x spacing
           !to_table(d.length_step / p.slope * t.travel_step,
                     row[m == 0 ? 0 : kDamperCoefficients - 1]))) {
        failed.rack = rack_of(r);
        return BuildStatus::out_of_range;
      }
    }
    // Left as it was when a coefficient does not fit: the travel at its
    // length node is there.
    const int slot = spline_line(row, 1, kTravelSolve);
    if (slot >= 0) {
      failed = {from_table(row[node_of(slot, kDamperIntervals) + 1]), rack_of(r)};
      return BuildStatus::out_of_range;
    }
  }
  if (!t.domain.steered) {
    for (int r = 0; r < kDamperRackCoefficients; ++r)
      if (r != 1)
        for (int i = 0; i < kDamperCoefficients; ++i) d.coefficients[r][i] = d.coefficients[1][i];
    return BuildStatus::ok;
  }
  // Along the rack: the end slopes from one-sided differences of the lines
  // (the length changes smoothly with the rack), then the spline, column
  // by column. Where one does not fit: on the row of its slot, at the
  // travel of that row's coefficient there (its own slot, intact): the
  // travel at the column's length node to within one length step's.
  for (int i = 0; i < kDamperCoefficients; ++i) {
    int32_t* const column = &d.coefficients[0][i];
    int slot = 0;
    // Rows of the column, kDamperCoefficients apart (ptrdiff_t: a pointer offset).
    constexpr std::ptrdiff_t kRow = kDamperCoefficients;
    if (to_table(end_slope(&column[kRow], kDamperCoefficients), column[0])) {
      slot = kDamperRackCoefficients - 1;
      if (to_table(end_slope(&column[(kDamperRackCoefficients - 2) * kRow], -kDamperCoefficients),
                   column[(kDamperRackCoefficients - 1) * kRow]))
        slot = spline_line(column, kDamperCoefficients, kDamperRackSolve);
    }
    if (slot >= 0) {
      const int r = node_of(slot, kDamperRackIntervals) + 1;
      failed = {from_table(d.coefficients[r][i]), rack_of(r)};
      return BuildStatus::out_of_range;
    }
  }
  return BuildStatus::ok;
}

namespace {

// Pass 4: the tables' estimate against the exact values at each check point
// (and, for a damper sensor, the estimate from the exact damper length).
struct CheckVisit {
  const Linkage<Fixed>& k;
  const CornerTables& t;
  Accuracy& acc;
  Fixed design_length;
  Fixed worst_share;  // the largest error over its budget so far
  void note(const Estimate& e, const Fixed (&exact)[kQuantities], const Target<Fixed>& at) {
    for (int q = 0; q < kQuantities; ++q) {
      const Fixed d = e.value[q] - exact[q];
      const Fixed error = d < Fixed() ? -d : d;
      if (error > acc.error[q]) {
        acc.error[q] = error;
        acc.travel[q] = at.travel;
        acc.rack[q] = at.rack;
      }
      const int per_unit = is_length(quantity_at(q)) ? kLengthBudgetPerMm : kAngleBudgetPerDegree;
      const Fixed share = error * Fixed::from_int(per_unit);
      if (share > worst_share) {
        worst_share = share;
        acc.worst = q;
      }
    }
  }
  BuildStatus operator()(int, int, const Pose<Fixed>& pose, const Target<Fixed>& at) {
    Fixed exact[kQuantities];
    values_of(alignment(k, pose), exact);
    note(estimate(t, at.travel, at.rack), exact, at);
    ++acc.points;
    if (t.domain.input == TravelInput::damper) {
      const Fixed length = damper_length(k, pose) - design_length;
      if (t.damper.length_min <= length && length <= t.damper.length_max) {
        Estimate e = {};
        estimate_reading_into(t, length, at.rack, e);
        note(e, exact, at);
        bool clamped = false;
        const Fixed off = wheel_travel(t, length, at.rack, clamped) - at.travel;
        const Fixed error = off < Fixed() ? -off : off;
        if (error > acc.damper_travel_error) acc.damper_travel_error = error;
        ++acc.damper_points;
      }
    }
    return BuildStatus::ok;
  }
};

// What walk() calls: pass 1's visitor or pass 4's.
struct Visit {
  NodeVisit* nodes;
  CheckVisit* check;
  BuildStatus operator()(int i, int j, const Pose<Fixed>& pose, const Target<Fixed>& at) {
    return nodes != nullptr ? (*nodes)(i, j, pose, at) : (*check)(i, j, pose, at);
  }
};

uint16_t permille(Fixed share) {
  const Fixed p = share * Fixed::from_int(1000);
  const int64_t r = (p.raw() + (Fixed::kOne - 1)) >> Fixed::kFractionBits;  // rounded up
  return r > 65535 ? uint16_t{65535} : static_cast<uint16_t>(r);
}

}  // namespace

bool march_to_node(const Linkage<Fixed>& k, Pose<Fixed>& pose, const Pose<Fixed>& guess,
                   const Target<Fixed>& from, const Target<Fixed>& at) {
  Pose<Fixed> trial = guess;
  bool ok = false;
  if (detail::substeps_for(from, at, kTableMarchStepMm) == 1) {
    SolveStatus status = SolveStatus::ok;
    ok = chord_newton(k, trial, at, status) >= 0;
  } else {
    trial = pose;
    ok = march(k, trial, from, at, kTableMarch).status == SolveStatus::ok;
  }
  if (!ok) {
    trial = pose;
    ok = march(k, trial, from, at).status == SolveStatus::ok;
  }
  if (ok) pose = trial;
  return ok;
}

BuildResult build_tables(const Linkage<Fixed>& k, const Domain& d, CornerTables& t) {
  BuildResult result = {};  // status ok
  const Fixed limit = Fixed::from_int(kMaxDomainMm);
  const bool inside = -limit <= d.travel_min && d.travel_max <= limit &&
                      (!d.steered || (-limit <= d.rack_min && d.rack_max <= limit));
  if (!(d.travel_min < d.travel_max) || (d.steered && !(d.rack_min < d.rack_max)) || !inside) {
    result.status = BuildStatus::bad_domain;
    return result;
  }
  t.domain = d;
  t.travel_step = (d.travel_max - d.travel_min) / Fixed::from_int(kTravelIntervals);
  t.inv_travel_step = Fixed::from_int(1) / t.travel_step;
  t.rack_step =
      d.steered ? (d.rack_max - d.rack_min) / Fixed::from_int(kRackIntervals) : Fixed::from_int(1);
  t.inv_rack_step = Fixed::from_int(1) / t.rack_step;
  t.budget_use_permille = 0;

  const bool damper = d.input == TravelInput::damper;
  if (damper && !k.geometry.has_damper) {
    result.status = BuildStatus::no_damper;
    return result;
  }
  const Fixed design_length = damper ? damper_length(k, design_pose(k)) : Fixed();
  Target<Fixed> failed = {Fixed(), Fixed()};
  NodeVisit nodes = {k, t, design_length};
  Visit visit_nodes = {&nodes, nullptr};
  result.status = walk(k, Grid{t, false}, visit_nodes, failed);
  if (result.status == BuildStatus::ok) result.status = solve_coefficients(t, failed);
  if (result.status == BuildStatus::ok && damper) result.status = solve_damper(t, failed);
  if (result.status == BuildStatus::ok) {
    CheckVisit check = {k, t, result.accuracy, design_length, Fixed()};
    Visit visit_checks = {nullptr, &check};
    result.status = walk(k, Grid{t, true}, visit_checks, failed);
    t.budget_use_permille = permille(check.worst_share);
    if (result.status == BuildStatus::ok && check.worst_share > Fixed::from_int(1))
      result.status = BuildStatus::over_budget;
  }
  result.travel = failed.travel;
  result.rack = failed.rack;
  return result;
}

}  // namespace kingpin::tables
