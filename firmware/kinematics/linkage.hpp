// The constraint model of a double A-arm corner: what stays fixed as the
// wheel moves, written as residuals of the nine unknown coordinates
// x = (UBJ, LBJ, TRO), the points kUnknowns names. Built once per geometry
// by make_linkage(), which also rejects geometries that cannot be solved.
//
// Residuals, all in millimetres, as kDistances and kHeight list them:
//   r0, r1  UBJ to upper_front, upper_rear  (UBJ on its arm circle)
//   r2, r3  LBJ to lower_front, lower_rear  (LBJ on its arm circle)
//   r4      UBJ to LBJ                       (upright)
//   r5, r6  TRO to UBJ, TRO to LBJ           (upright)
//   r7      TRO to tie_rod_inner + rack * rack_axis   (tie rod)
//   r8      wheel-centre height - (design height + travel)
// A distance residual is (|p - q|^2 - L^2) / (2L): it equals |p - q| - L to
// first order, and its gradient is the unit vector (p - q) / L, so every
// Jacobian entry of r0..r7 lies in [-1, 1] — well scaled for fixed point.
//
// Dependent mechanisms (the next issue's rocker, and what it carries) do
// not enter these residuals: each is solved after the corner's 9 x 9 solve
// from the upright's and arms' pose, like the damper's arm point
// (characteristics.hpp), so the real-time solve keeps its size and bounds.
#pragma once

#include "kinematics/body_frame.hpp"
#include "kinematics/corner_geometry.hpp"
#include "kinematics/number_traits.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

constexpr int kUnknowns = 9;                         // UBJ, LBJ, TRO coordinates
constexpr int kDistanceResiduals = 8;                // r0..r7
constexpr int kHeightResidual = kDistanceResiduals;  // r8, the last

// The solved points, in the order of their unknown blocks (x, y, z each).
constexpr int kUnknownBlocks = 3;
constexpr PointId kUnknownPoints[kUnknownBlocks] = {
    PointId::upper_ball_joint, PointId::lower_ball_joint, PointId::tie_rod_outer};

// A distance constraint: `first`, a solved point, stays at its design
// distance from `second`, another solved point or a chassis (or rack) point.
struct DistanceConstraint {
  PointId first;
  PointId second;
};
constexpr DistanceConstraint kDistances[kDistanceResiduals] = {
    {PointId::upper_ball_joint, PointId::upper_front},
    {PointId::upper_ball_joint, PointId::upper_rear},
    {PointId::lower_ball_joint, PointId::lower_front},
    {PointId::lower_ball_joint, PointId::lower_rear},
    {PointId::upper_ball_joint, PointId::lower_ball_joint},
    {PointId::tie_rod_outer, PointId::upper_ball_joint},
    {PointId::tie_rod_outer, PointId::lower_ball_joint},
    {PointId::tie_rod_outer, PointId::tie_rod_inner}};

// The height constraint r8: `point`, rigid with the upright, at its design
// height plus the target's travel.
struct HeightConstraint {
  PointId point;
};
constexpr HeightConstraint kHeight = {PointId::wheel_centre};

template <typename T>
struct Pose {
  Vec3<T> ubj;
  Vec3<T> lbj;
  Vec3<T> tro;
};

// Where the corner is asked to be: wheel travel (wheel-centre rise from
// design, bump +) and rack travel (tie-rod inner along the rack axis), mm.
template <typename T>
struct Target {
  T travel;
  T rack;
};

template <typename T>
struct Linkage {
  CornerGeometry<T> geometry;
  T length[kDistanceResiduals];      // design lengths, mm
  T length_sq[kDistanceResiduals];   // length * length, mm^2
  T inv_length[kDistanceResiduals];  // 1 / length
  BodyCoefficients<T> wheel_centre;  // kHeight's point (WC) - LBJ in (UBJ-LBJ, TRO-LBJ, w)
  BodyCoefficients<T> spin_axis;     // spin axis in the same basis
  BodyCoefficients<T> damper_arm;    // arm point - pivot in the arm's basis
};

enum class GeometryFault : unsigned char {
  none,
  coincident_points,         // point_a and point_b closer than min_separation
  ball_joint_on_axis,        // point_a (a ball joint) on its pivot axis
  upright_degenerate,        // UBJ, LBJ, TRO collinear
  steering_axis_downward,    // UBJ not above LBJ
  bad_wheel_radius,          // radius not positive
  bad_rack_axis,             // rack axis not a unit vector
  bad_spin_axis,             // spin axis not a unit vector
  bad_track,                 // track not positive
  contact_point_off_origin,  // design contact point not at the origin
  design_locked,             // Jacobian singular at design: no motion possible
  damper_degenerate,         // damper arm point on the pivot axis, or zero length
  out_of_range,              // point_a has a coordinate beyond +-kMaxCoordinateMm (value)
};

template <typename T>
struct GeometryCheck {
  GeometryFault fault;
  PointId point_a;
  PointId point_b;
  T value;  // the offending distance or magnitude, mm (0 where meaningless)
};

// --- residuals --------------------------------------------------------------

template <typename T>
constexpr Vec3<T> rack_inner(const Linkage<T>& k, const T& rack) {
  return k.geometry.points.at(PointId::tie_rod_inner) + rack * k.geometry.rack_axis;
}

template <typename T>
constexpr Vec3<T> wheel_centre_of(const Linkage<T>& k, const Pose<T>& p) {
  return p.lbj + body_point(k.wheel_centre, p.ubj - p.lbj, p.tro - p.lbj);
}

template <typename T>
constexpr Vec3<T> spin_axis_of(const Linkage<T>& k, const Pose<T>& p) {
  return body_point(k.spin_axis, p.ubj - p.lbj, p.tro - p.lbj);
}

namespace detail {

template <typename T>
constexpr T distance_residual(const Vec3<T>& d, const T& length_sq, const T& inv_length) {
  return Half<T>::of((norm2(d) - length_sq) * inv_length);
}

// The unknown block of a solved point (0 UBJ, 1 LBJ, 2 TRO), kFixed for
// any other.
constexpr int kFixed = -1;
constexpr int block_of(PointId id) {
  for (int b = 0; b < kUnknownBlocks; ++b)
    if (kUnknownPoints[b] == id) return b;
  return kFixed;
}

// What each distance residual joins, resolved from kDistances and kPoints
// at compile time so the solve reads one small table: the unknown blocks
// (second is kFixed for a chassis or rack point) and, for a fixed end, the
// point and whether the rack carries it.
struct Joins {
  signed char first;
  signed char second;
  bool on_rack;
  PointId fixed;
};
struct JoinTable {
  Joins of[kDistanceResiduals];
};
constexpr JoinTable make_joins() {
  JoinTable t = {};
  for (int i = 0; i < kDistanceResiduals; ++i) {
    const DistanceConstraint& c = kDistances[i];
    t.of[i] = {static_cast<signed char>(block_of(c.first)),
               static_cast<signed char>(block_of(c.second)),
               kPoints[index_of(c.second)].body == Body::rack, c.second};
  }
  return t;
}
constexpr JoinTable kJoins = make_joins();
constexpr const Joins& joins(int residual) { return kJoins.of[residual]; }

template <typename T>
constexpr const Vec3<T>& block(const Pose<T>& p, int b) {
  return b == 0 ? p.ubj : (b == 1 ? p.lbj : p.tro);
}

// The fixed end of residual i (second is kFixed): a chassis point, or the
// rack's point moved by `rack`.
template <typename T>
constexpr Vec3<T> fixed_end(const Linkage<T>& k, int residual, const T& rack) {
  const Joins& j = joins(residual);
  return j.on_rack ? rack_inner(k, rack) : k.geometry.points.at(j.fixed);
}

// Vector from the second end to the first of residual i.
template <typename T>
constexpr Vec3<T> residual_vector(const Linkage<T>& k, const Pose<T>& p, int i, const T& rack) {
  const Joins& j = joins(i);
  const Vec3<T>& a = block(p, j.first);
  return j.second == kFixed ? a - fixed_end(k, i, rack) : a - block(p, j.second);
}

}  // namespace detail

// All nine residuals at pose p for target t.
template <typename T>
constexpr void residuals(const Linkage<T>& k, const Pose<T>& p, const Target<T>& t,
                         T (&r)[kUnknowns]) {
  for (int i = 0; i < kDistanceResiduals; ++i) {
    r[i] = detail::distance_residual(detail::residual_vector(k, p, i, t.rack), k.length_sq[i],
                                     k.inv_length[i]);
  }
  const T wheel_centre_y =
      p.lbj.y + body_point_height(k.wheel_centre, p.ubj - p.lbj, p.tro - p.lbj);
  r[kHeightResidual] = wheel_centre_y - (k.geometry.points.at(kHeight.point).y + t.travel);
}

// Jacobian dr/dx at pose p (rows: residuals, columns: UBJ xyz, LBJ xyz, TRO xyz).
template <typename T>
constexpr void jacobian(const Linkage<T>& k, const Pose<T>& p, const T& rack,
                        T (&jac)[kUnknowns][kUnknowns]) {
  const T zero = Math<T>::from_int(0);
  for (int i = 0; i < kUnknowns; ++i)
    for (int c = 0; c < kUnknowns; ++c) jac[i][c] = zero;
  for (int i = 0; i < kDistanceResiduals; ++i) {
    const detail::Joins& j = detail::joins(i);
    const Vec3<T> g = k.inv_length[i] * detail::residual_vector(k, p, i, rack);
    const T gc[3] = {g.x, g.y, g.z};
    for (int c = 0; c < 3; ++c) {
      jac[i][3 * j.first + c] = gc[c];
      if (j.second != detail::kFixed) jac[i][3 * j.second + c] = zero - gc[c];
    }
  }
  // r8 = WC.y = LBJ.y + body_point(u, v).y with u = UBJ-LBJ, v = TRO-LBJ:
  // its gradient in u and in v, and LBJ's through both and its own y.
  Vec3<T> du = {};
  Vec3<T> dv = {};
  body_point_height_gradient(k.wheel_centre, p.ubj - p.lbj, p.tro - p.lbj, du, dv);
  const T one = Math<T>::from_int(1);
  const T gu[3] = {du.x, du.y, du.z};
  const T gv[3] = {dv.x, dv.y, dv.z};
  for (int a = 0; a < 3; ++a) {
    jac[kHeightResidual][a] = gu[a];
    jac[kHeightResidual][6 + a] = gv[a];
    jac[kHeightResidual][3 + a] = (a == 1 ? one : zero) - gu[a] - gv[a];
  }
}

template <typename T>
constexpr Pose<T> design_pose(const Linkage<T>& k) {
  const Hardpoints<T>& h = k.geometry.points;
  return {h.at(kUnknownPoints[0]), h.at(kUnknownPoints[1]), h.at(kUnknownPoints[2])};
}

}  // namespace kingpin
