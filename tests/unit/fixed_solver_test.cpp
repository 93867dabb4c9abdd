// The generic solver instantiated with Fixed (Q39.24): the same templates
// the double engine runs, held to the double engine and to the independent
// exact oracle at every pose of a travel x rack grid, on the FS front corner
// and the two example files. The budget is the core's: angles 0.002 deg,
// positions 0.01 mm, scrub and trail 0.02 mm.
#include <math.h>
#include <stdio.h>

#include <string>

#include "common/fixed_convert.hpp"
#include "common/math_double.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "model/geometry_file.hpp"
#include "support/exact_oracle.hpp"
#include "support/fixed_helpers.hpp"
#include "support/test_geometries.hpp"

#include "CppUTest/TestHarness.h"

using fixed_helpers::Worst;
using kingpin::CornerGeometry;
using kingpin::Linkage;
using kingpin::Vec3;
using kingpin::fixed::Fixed;
using kingpin::host::to_double;
using kingpin::host::to_fixed;

namespace {

constexpr double kAngleTol = 0.002;    // deg
constexpr double kPosTol = 0.01;       // mm
constexpr double kLenTol = 0.02;       // mm, scrub and trail
constexpr double kResidualTol = 1e-4;  // mm, link lengths of the fixed pose, in double

struct Corner {
  CornerGeometry<double> g;
  Linkage<double> kd;
  Linkage<Fixed> kf;
};

Corner corner_of(const CornerGeometry<double>& g) {
  Corner c{};
  c.g = g;
  CHECK(kingpin::make_linkage(g, c.kd).fault == kingpin::GeometryFault::none);
  CHECK(kingpin::make_linkage(to_fixed(g), c.kf).fault == kingpin::GeometryFault::none);
  return c;
}

CornerGeometry<double> example(const char* name) {
  return kingpin::host::load_geometry(fixed_helpers::example_path(name)).design.geometry;
}

// The answer of one engine (or the oracle) at one target, in double.
struct Answer {
  double angle[5];        // camber, toe, caster, KPI, steer
  double length[2];       // scrub, trail
  Vec3<double> point[5];  // UBJ, LBJ, TRO, WC, CP
};
const char* const kAngleNames[5] = {"camber", "toe", "caster", "KPI", "steer"};
const char* const kLengthNames[2] = {"scrub", "trail"};
const char* const kPointNames[5] = {"UBJ", "LBJ", "TRO", "WC", "CP"};

Answer answer_of(const kingpin::Characteristics<double>& c) {
  return {{c.camber_deg, c.toe_deg, c.caster_deg, c.kpi_deg, c.steer_deg},
          {c.scrub_mm, c.trail_mm},
          {c.ubj, c.lbj, c.tro, c.wheel_centre, c.contact_point}};
}

Answer answer_of(const kingpin::Characteristics<Fixed>& c) {
  return {{to_double(c.camber_deg), to_double(c.toe_deg), to_double(c.caster_deg),
           to_double(c.kpi_deg), to_double(c.steer_deg)},
          {to_double(c.scrub_mm), to_double(c.trail_mm)},
          {to_double(c.ubj), to_double(c.lbj), to_double(c.tro), to_double(c.wheel_centre),
           to_double(c.contact_point)}};
}

Answer answer_of(const oracle::Solution& s) {
  CHECK(s.solved);
  const oracle::Angles& a = s.angles;
  return {{a.camber_deg, a.toe_deg, a.caster_deg, a.kpi_deg, a.steer_deg},
          {a.scrub_mm, a.trail_mm},
          {s.pose.ubj, s.pose.lbj, s.pose.tro, s.pose.wheel_centre, s.pose.contact_point}};
}

// Worst differences of the fixed engine from one reference.
struct Errors {
  Worst angle;
  Worst joint;  // UBJ, LBJ, TRO
  Worst wheel;  // WC, CP
  Worst length;
};

std::string where(const char* what, double travel, double rack) {
  char buf[160];
  snprintf(buf, sizeof buf, "%s at travel %.2f, rack %.2f", what, travel, rack);
  return buf;
}

void compare(const Answer& fixed, const Answer& ref, const char* ref_name, double travel,
             double rack, Errors& e) {
  for (int i = 0; i < 5; ++i) {
    const double d = fabs(fixed.angle[i] - ref.angle[i]);
    e.angle.note(d, travel, rack);
    if (!(d <= kAngleTol))
      FAIL(where((std::string(kAngleNames[i]) + " vs " + ref_name + " off by " + std::to_string(d) +
                  " deg")
                     .c_str(),
                 travel, rack)
               .c_str());
    const double p = geometries::distance(fixed.point[i], ref.point[i]);
    (i < 3 ? e.joint : e.wheel).note(p, travel, rack);
    if (!(p <= kPosTol))
      FAIL(where((std::string(kPointNames[i]) + " vs " + ref_name + " off by " + std::to_string(p) +
                  " mm")
                     .c_str(),
                 travel, rack)
               .c_str());
  }
  for (int i = 0; i < 2; ++i) {
    const double d = fabs(fixed.length[i] - ref.length[i]);
    e.length.note(d, travel, rack);
    if (!(d <= kLenTol))
      FAIL(where((std::string(kLengthNames[i]) + " vs " + ref_name + " off by " +
                  std::to_string(d) + " mm")
                     .c_str(),
                 travel, rack)
               .c_str());
  }
}

// How far the fixed pose, taken exactly into double, is from closing the
// links: each link's length against its design length, computed here from
// the double geometry, and the wheel centre's height against the target.
double closure_error(const Corner& c, const kingpin::Pose<double>& p, double travel, double rack) {
  using geometries::distance;
  const kingpin::Hardpoints<double>& h = c.g.points;
  const Vec3<double> tri = {h.at(kingpin::PointId::tie_rod_inner).x + rack * c.g.rack_axis.x,
                            h.at(kingpin::PointId::tie_rod_inner).y + rack * c.g.rack_axis.y,
                            h.at(kingpin::PointId::tie_rod_inner).z + rack * c.g.rack_axis.z};
  const double pairs[8][2] = {
      {distance(p.ubj, h.at(kingpin::PointId::upper_front)),
       distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_front))},
      {distance(p.ubj, h.at(kingpin::PointId::upper_rear)),
       distance(h.at(kingpin::PointId::upper_ball_joint), h.at(kingpin::PointId::upper_rear))},
      {distance(p.lbj, h.at(kingpin::PointId::lower_front)),
       distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_front))},
      {distance(p.lbj, h.at(kingpin::PointId::lower_rear)),
       distance(h.at(kingpin::PointId::lower_ball_joint), h.at(kingpin::PointId::lower_rear))},
      {distance(p.ubj, p.lbj), distance(h.at(kingpin::PointId::upper_ball_joint),
                                        h.at(kingpin::PointId::lower_ball_joint))},
      {distance(p.tro, p.ubj),
       distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::upper_ball_joint))},
      {distance(p.tro, p.lbj),
       distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::lower_ball_joint))},
      {distance(p.tro, tri),
       distance(h.at(kingpin::PointId::tie_rod_outer), h.at(kingpin::PointId::tie_rod_inner))}};
  double worst = 0.0;
  for (const auto& pair : pairs) worst = fmax(worst, fabs(pair[0] - pair[1]));
  // The wheel centre of the fixed pose, carried by the double engine's body
  // frame: its height must be the target's.
  const double wc_y = kingpin::wheel_centre_of(c.kd, p).y;
  return fmax(worst, fabs(wc_y - (h.at(kingpin::PointId::wheel_centre).y + travel)));
}

struct GridResult {
  Errors vs_double;
  Errors vs_oracle;
  Worst residual;
  int poses = 0;
  int worst_iterations_per_substep = 0;
};

// Every target of the grid solved from design, as a fresh call would (with
// the simulator's march policy unless told otherwise).
GridResult check_grid(const Corner& c, int rack_steps,
                      const kingpin::MarchPolicy& policy = kingpin::kExactMarch) {
  GridResult res;
  const oracle::ExactOracle o(c.g);
  const int travel_steps = 24;  // -60..60 by 5
  for (int j = 0; j <= rack_steps; ++j)
    for (int i = 0; i <= travel_steps; ++i) {
      const double travel = -60.0 + 5.0 * i;
      const double rack = rack_steps == 0 ? 0.0 : -20.0 + 2.5 * j;
      kingpin::Pose<Fixed> pose = kingpin::design_pose(c.kf);
      const kingpin::Target<Fixed> to = {to_fixed(travel), to_fixed(rack)};
      const kingpin::SolveReport<Fixed> r =
          kingpin::march(c.kf, pose, kingpin::Target<Fixed>{Fixed(), Fixed()}, to, policy);
      if (r.status != kingpin::SolveStatus::ok)
        FAIL(where("fixed solve failed", travel, rack).c_str());
      CHECK(r.iterations <= r.substeps * kingpin::kMaxNewtonIterations);
      const int per = (r.iterations + r.substeps - 1) / r.substeps;
      if (per > res.worst_iterations_per_substep) res.worst_iterations_per_substep = per;
      const Answer fixed = answer_of(kingpin::characteristics(c.kf, pose, to));

      const geometries::Solved d = geometries::solve_from_design(c.kd, travel, rack);
      CHECK(d.report.status == kingpin::SolveStatus::ok);
      compare(fixed, answer_of(d.c), "double", travel, rack, res.vs_double);
      compare(fixed, answer_of(o.solve(travel, rack)), "oracle", travel, rack, res.vs_oracle);

      const double closure = closure_error(c, fixed_helpers::to_double(pose), travel, rack);
      res.residual.note(closure, travel, rack);
      if (!(closure <= kResidualTol))
        FAIL(where(("fixed pose misses closure by " + std::to_string(closure) + " mm").c_str(),
                   travel, rack)
                 .c_str());
      ++res.poses;
    }
  return res;
}

std::string worst_text(const char* name, const Worst& w, const char* unit) {
  char buf[200];
  snprintf(buf, sizeof buf, "%s %.3g %s (travel %.1f, rack %.1f)", name, w.error, unit, w.travel,
           w.rack);
  return buf;
}

void report(const char* corner, const GridResult& r) {
  const std::string line =
      std::string(corner) + ": " + std::to_string(r.poses) +
      " poses; vs double: " + worst_text("angle", r.vs_double.angle, "deg") + ", " +
      worst_text("joints", r.vs_double.joint, "mm") + ", " +
      worst_text("WC/CP", r.vs_double.wheel, "mm") + ", " +
      worst_text("scrub/trail", r.vs_double.length, "mm") +
      "; vs oracle: " + worst_text("angle", r.vs_oracle.angle, "deg") + ", " +
      worst_text("joints", r.vs_oracle.joint, "mm") + ", " +
      worst_text("WC/CP", r.vs_oracle.wheel, "mm") + ", " +
      worst_text("scrub/trail", r.vs_oracle.length, "mm") + "; " +
      worst_text("closure", r.residual, "mm") +
      "; Newton iterations per sub-step <= " + std::to_string(r.worst_iterations_per_substep);
  UT_PRINT(line.c_str());
}

}  // namespace

TEST_GROUP(FixedSolver){};

TEST(FixedSolver, FsFrontGridMatchesDoubleAndOracle) {
  const Corner c = corner_of(geometries::fs_front());
  report("fs_front", check_grid(c, 16));  // rack -20..20 by 2.5
}

TEST(FixedSolver, FsRearExampleTravelMatchesDoubleAndOracle) {
  const Corner c = corner_of(example("fs_rear.toml"));
  report("fs_rear.toml", check_grid(c, 0));
}

TEST(FixedSolver, RoadFrontExampleGridMatchesDoubleAndOracle) {
  const Corner c = corner_of(example("road_front.toml"));
  report("road_front.toml", check_grid(c, 16));
}

// The table build's policy (chord Newton, sub-steps up to 8 mm) is held to
// the same references and budgets as the simulator's.
TEST(FixedSolver, TablePolicyGridMatchesDoubleAndOracle) {
  const kingpin::MarchPolicy table = {8, kingpin::NewtonKind::chord};
  report("fs_front, table policy", check_grid(corner_of(geometries::fs_front()), 16, table));
  report("road_front.toml, table policy",
         check_grid(corner_of(example("road_front.toml")), 16, table));
}

// Chord Newton stops only at the same tolerance as Newton: from each
// solved neighbour 2.5 mm and 5 mm away, its pose's residuals are within
// newton_tolerance(), and it lands within a few quanta of Newton's pose.
TEST(FixedSolver, ChordNewtonConvergesToNewtonsTolerance) {
  const Corner c = corner_of(geometries::fs_front());
  const Fixed tol = kingpin::Math<Fixed>::newton_tolerance();
  double worst_gap = 0.0;
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 12; ++i) {
      const double travel = -60.0 + 10.0 * i, rack = -20.0 + 5.0 * j;
      const kingpin::Target<Fixed> from = {to_fixed(travel), to_fixed(rack)};
      kingpin::Pose<Fixed> start = kingpin::design_pose(c.kf);
      CHECK(kingpin::march(c.kf, start, kingpin::Target<Fixed>{Fixed(), Fixed()}, from).status ==
            kingpin::SolveStatus::ok);
      const kingpin::Target<Fixed> tos[] = {{to_fixed(travel + 5.0), from.rack},
                                            {from.travel, to_fixed(rack + 2.5)}};
      for (const kingpin::Target<Fixed>& to : tos) {
        kingpin::Pose<Fixed> chord = start, full = start;
        kingpin::SolveStatus sc = kingpin::SolveStatus::singular, sf = sc;
        const int ic = kingpin::chord_newton(c.kf, chord, to, sc);
        const int in = kingpin::newton(c.kf, full, to, sf);
        CHECK(sc == kingpin::SolveStatus::ok && sf == kingpin::SolveStatus::ok);
        CHECK(ic >= 1 && ic <= kingpin::kMaxNewtonIterations && in >= 1);
        Fixed r[kingpin::kUnknowns];
        kingpin::residuals(c.kf, chord, to, r);
        for (const Fixed& v : r) CHECK(kingpin::Math<Fixed>::abs(v) <= tol);
        const kingpin::Pose<double> a = fixed_helpers::to_double(chord);
        const kingpin::Pose<double> b = fixed_helpers::to_double(full);
        worst_gap = fmax(worst_gap, fmax(geometries::distance(a.ubj, b.ubj),
                                         fmax(geometries::distance(a.lbj, b.lbj),
                                              geometries::distance(a.tro, b.tro))));
      }
    }
  CHECK(worst_gap <= 2e-6);  // mm: about 30 quanta
  UT_PRINT(("chord vs full Newton: worst joint gap " + std::to_string(worst_gap) + " mm").c_str());
}

// Each sub-step of a walk in single sub-steps (<= 2 mm) converges within
// the bound, the solver warm-started from its neighbour as a sweep uses it.
TEST(FixedSolver, WalkConvergesWithinTheIterationBound) {
  const Corner c = corner_of(geometries::fs_front());
  kingpin::Pose<Fixed> pose = kingpin::design_pose(c.kf);
  kingpin::Target<Fixed> at = {Fixed(), Fixed()};
  int worst = 0;
  // Out to (-60, -20), then serpentine rows of travel 2 mm apart.
  for (int j = 0; j <= 20; ++j) {
    const double rack = -20.0 + 2.0 * j;
    for (int i = 0; i <= 60; ++i) {
      const double travel = (j % 2 == 0) ? -60.0 + 2.0 * i : 60.0 - 2.0 * i;
      const kingpin::Target<Fixed> to = {to_fixed(travel), to_fixed(rack)};
      const kingpin::SolveReport<Fixed> r = kingpin::march(c.kf, pose, at, to);
      if (r.status != kingpin::SolveStatus::ok) FAIL(where("walk failed", travel, rack).c_str());
      if (j > 0 || i > 0) {
        if (r.substeps != 1) FAIL(where("more than one sub-step", travel, rack).c_str());
      }
      const int per = r.iterations / r.substeps;
      if (per > worst) worst = per;
      CHECK(per <= kingpin::kMaxNewtonIterations);
      at = to;
    }
  }
  UT_PRINT(("walk: worst Newton iterations in one sub-step " + std::to_string(worst)).c_str());
}
