// Design-position description of one left-hand double A-arm corner, in the
// seed paper's frame: origin at the design contact-patch centre, X outboard
// (left), Y up, Z forward; millimetres.
#pragma once

#include "kinematics/vec3.hpp"

namespace kingpin {

// The coordinate range every engine supports: each coordinate of every hard
// point and damper point within +-kMaxCoordinateMm of the origin (the design
// contact-patch centre), a 10 m cube; make_linkage() refuses anything
// outside. Within it the fixed-point engine's largest intermediate values
// (squared distances, ~1e9 mm^2) stay 500 times inside Q39.24's range and
// the double engine's rounding stays below its 1e-11 mm tolerance; the
// largest real suspensions are under 3 m across.
constexpr int kMaxCoordinateMm = 5000;

// Every named point of a corner, by its index in kPoints (the order used in
// error reports).
enum class PointId : unsigned char {
  upper_front,
  upper_rear,
  upper_ball_joint,
  lower_front,
  lower_rear,
  lower_ball_joint,
  tie_rod_inner,
  tie_rod_outer,
  wheel_centre,
  damper_chassis,
  damper_arm_point,
};

// The bodies a point is fixed in. The arms are named for what carries a
// damper (Body::damper_carrier resolves to one of them); the next issue's
// rocker is a further carrier, solved after the corner from the arms' pose.
enum class Body : unsigned char {
  chassis,  // fixed
  rack,     // the chassis point carried by the rack: + rack * rack_axis
  upright,  // moves with the solved pose (UBJ, LBJ, TRO)
  upper_arm,
  lower_arm,
  damper_carrier,  // the body CornerGeometry::damper_carrier names
};

// One named point: its id, where a corner file gives it (key `name` of
// table [`table`]: "hardpoints.upper_front", "damper.chassis", ...), and
// its body.
struct PointInfo {
  PointId id;
  const char* table;
  const char* name;
  Body body;
};

constexpr int kPointCount = 11;     // every point of kPoints
constexpr int kHardpointCount = 9;  // the linkage's: upper_front .. wheel_centre;
                                    // the rest are the damper's
constexpr PointInfo kPoints[kPointCount] = {
    {PointId::upper_front, "hardpoints", "upper_front", Body::chassis},
    {PointId::upper_rear, "hardpoints", "upper_rear", Body::chassis},
    {PointId::upper_ball_joint, "hardpoints", "upper_ball_joint", Body::upright},
    {PointId::lower_front, "hardpoints", "lower_front", Body::chassis},
    {PointId::lower_rear, "hardpoints", "lower_rear", Body::chassis},
    {PointId::lower_ball_joint, "hardpoints", "lower_ball_joint", Body::upright},
    {PointId::tie_rod_inner, "hardpoints", "tie_rod_inner", Body::rack},
    {PointId::tie_rod_outer, "hardpoints", "tie_rod_outer", Body::upright},
    {PointId::wheel_centre, "hardpoints", "wheel_centre", Body::upright},
    {PointId::damper_chassis, "damper", "chassis", Body::chassis},
    {PointId::damper_arm_point, "damper", "arm_point", Body::damper_carrier},
};

constexpr int index_of(PointId id) { return static_cast<int>(id); }

namespace detail {
constexpr bool points_in_id_order() {
  for (int i = 0; i < kPointCount; ++i)
    if (index_of(kPoints[i].id) != i) return false;
  return true;
}
}  // namespace detail
static_assert(detail::points_in_id_order(), "kPoints[i] must describe PointId i");

// A wishbone: its chassis pivots and its ball joint, and the body it is.
struct Arm {
  Body body;  // Body::upper_arm or Body::lower_arm
  PointId front;
  PointId rear;
  PointId joint;
};
constexpr int kArmCount = 2;
constexpr Arm kArms[kArmCount] = {
    {Body::upper_arm, PointId::upper_front, PointId::upper_rear, PointId::upper_ball_joint},
    {Body::lower_arm, PointId::lower_front, PointId::lower_rear, PointId::lower_ball_joint},
};

// The wishbone that is `body` (Body::upper_arm or Body::lower_arm).
constexpr const Arm& arm_of(Body body) { return body == Body::upper_arm ? kArms[0] : kArms[1]; }

// Every point, stored by PointId. The damper's two are meaningful only when
// CornerGeometry::has_damper is set. Indexing takes a PointId, so an index
// is always one of kPoints.
template <typename T>
struct Hardpoints {
  Vec3<T> point[kPointCount];

  constexpr const Vec3<T>& at(PointId id) const { return point[index_of(id)]; }
  constexpr Vec3<T>& at(PointId id) { return point[index_of(id)]; }
};

template <typename T>
struct CornerGeometry {
  Hardpoints<T> points;
  Vec3<T> spin_axis;  // unit, pointing outboard, at the design position
  T wheel_radius;     // mm, loaded radius: wheel centre to contact point
  T static_toe_deg;   // toe at design, toe-in positive
  Vec3<T> rack_axis;  // unit: the tie-rod inner's motion per mm of rack
  bool has_track;
  T track;              // mm, contact-patch centre to centre
  bool has_damper;      // damper_chassis, damper_arm_point and the carrier given
  Body damper_carrier;  // what carries damper_arm_point: Body::upper_arm or lower_arm
};

}  // namespace kingpin
