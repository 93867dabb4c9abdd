#include "tables/build_tables.hpp"

#include "kinematics/characteristics.hpp"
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

bool store(CornerTables& t, int j, int i, const Alignment<Fixed>& a) {
  const Fixed v[kQuantities] = {a.camber_deg, a.toe_deg, a.caster_deg,
                                a.kpi_deg,    a.scrub_mm, a.trail_mm};
  for (int q = 0; q < kQuantities; ++q)
    if (!to_table(v[q], t.values[q][j][i])) return false;
  return true;
}

// The last nodes solved along one line of the grid (the travel spine, or
// one pass out along the rack), which are equally spaced: from them, where
// the next node's pose probably is.
class Line {
 public:
  explicit Line(const Pose<Fixed>& start) : pose_{start, start, start} {}
  const Pose<Fixed>& last() const { return pose_[0]; }
  // A node of the line is solved: it becomes last().
  void push(const Pose<Fixed>& p) {
    pose_[2] = pose_[1];
    pose_[1] = pose_[0];
    pose_[0] = p;
    if (nodes_ < 3) ++nodes_;
  }
  bool can_predict() const { return nodes_ >= 2; }
  // The next node's pose extrapolated from the last three nodes (a
  // parabola; a line from two): an error of third order in the node
  // spacing, so one or two chord steps close it.
  Pose<Fixed> predicted() const {
    return {predict(&Pose<Fixed>::ubj), predict(&Pose<Fixed>::lbj), predict(&Pose<Fixed>::tro)};
  }

 private:
  Vec3<Fixed> predict(Vec3<Fixed> Pose<Fixed>::*point) const {
    const Vec3<Fixed>& a = pose_[0].*point;  // newest
    const Vec3<Fixed>& b = pose_[1].*point;
    const Vec3<Fixed>& c = pose_[2].*point;
    const Vec3<Fixed> d = a - b;
    if (nodes_ < 3) return a + d;  // 2a - b
    const Vec3<Fixed> step = d + d + d;  // 3a - 3b + c
    return step + c;
  }

  Pose<Fixed> pose_[3];  // newest first
  int nodes_ = 0;        // nodes pushed, up to 3
};

// Solves the node at `at` from the line's last pose, solved at `from`.
bool solve_along(const Linkage<Fixed>& k, Line& line, const Target<Fixed>& from,
                 const Target<Fixed>& at) {
  Pose<Fixed> pose = line.last();
  if (!march_to_node(k, pose, line.can_predict() ? line.predicted() : pose, from, at))
    return false;
  line.push(pose);
  return true;
}

// Solves node (i, j) along `line` from `from`; on success the line and
// `from` move to the node and its values are stored.
BuildStatus solve_node(const Linkage<Fixed>& k, CornerTables& t, int i, int j, Line& line,
                       Target<Fixed>& from) {
  const Target<Fixed> at = {node_travel(t, i), t.domain.steered ? node_rack(t, j) : Fixed()};
  if (!solve_along(k, line, from, at)) return BuildStatus::unreachable;
  from = at;
  return store(t, j, i, alignment(k, line.last())) ? BuildStatus::ok : BuildStatus::out_of_range;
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
  BuildResult result = {BuildStatus::ok, Fixed(), Fixed()};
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
  t.rack_step = d.steered ? (d.rack_max - d.rack_min) / Fixed::from_int(kRackIntervals)
                          : Fixed::from_int(1);
  t.inv_rack_step = Fixed::from_int(1) / t.rack_step;

  // Along travel at rack 0, then from each travel node out along the rack,
  // ascending through the nodes at rack >= 0 and descending through the rest.
  Line spine(design_pose(k));
  Target<Fixed> spine_at = {Fixed(), Fixed()};
  const int rows = d.steered ? kRackNodes : 1;
  int first_up = 0;  // first rack node >= 0
  while (first_up < rows - 1 && d.steered && node_rack(t, first_up) < Fixed()) ++first_up;
  for (int i = 0; i < kTravelNodes; ++i) {
    const Target<Fixed> on_spine = {node_travel(t, i), Fixed()};
    if (!solve_along(k, spine, spine_at, on_spine)) {
      result = {BuildStatus::unreachable, on_spine.travel, Fixed()};
      return result;
    }
    spine_at = on_spine;
    for (int pass = 0; pass < 2; ++pass) {
      Line line(spine.last());
      Target<Fixed> from = spine_at;
      const int begin = pass == 0 ? first_up : first_up - 1;
      const int end = pass == 0 ? rows : -1;
      const int step = pass == 0 ? 1 : -1;
      for (int j = begin; j != end; j += step) {
        const BuildStatus s = solve_node(k, t, i, j, line, from);
        if (s != BuildStatus::ok) {
          result = {s, node_travel(t, i), d.steered ? node_rack(t, j) : Fixed()};
          return result;
        }
      }
    }
    for (int j = rows; j < kRackNodes; ++j)  // a rear corner: every row alike
      for (int q = 0; q < kQuantities; ++q) t.values[q][j][i] = t.values[q][0][i];
  }
  return result;
}

}  // namespace kingpin::tables
