// An independent whole-axle reference for the vehicle tests, after the
// review's Python solver (two corners, both contact patches on one plane of
// the ground's normal, the mean travel given), built on the corner oracle
// (exact_oracle.hpp) and sharing no code with host/vehicle or
// firmware/kinematics: its own vectors, its own body placement, its own
// contact patch and ground geometry, written from docs/conventions.md.
//
// Body frame: x forward, y left, z up. A wheel's corner frame: X outboard
// (for a right wheel, to the right), Y up, Z forward, origin at
// (forward, side * lateral, 0) in the body.
#pragma once

#include "kinematics/corner_geometry.hpp"
#include "support/exact_oracle.hpp"

namespace axle_oracle {

using Point = kingpin::Vec3<double>;

// A wheel as the car places it (data only).
struct Wheel {
  kingpin::CornerGeometry<double> geometry;  // its corner, corner frame
  double side;                               // +1 left, -1 right
  double lateral;                            // |body y| of the corner origin
  double forward;                            // body x of the corner origin
  double ground_offset;  // design contact patch height above the ground, counted as on it
};

// One wheel at a solved pose, on a ground of body normal n.
struct OnGround {
  double travel;         // the corner's
  Point contact_patch;   // the wheel's lowest point along n, corner frame
  double height;         // n . (patch in the body, its offset taken off)
  double scrub;          // in the ground: along the ground's outboard axis (n x f, signed by side)
  double trail;          // along f, the body's x laid on the ground
  double scrub_heading;  // along the wheel's outboard direction in the ground
  double trail_heading;  // along the wheel's heading in the ground
  double camber_ground_deg;
};

struct Axle {
  bool solved;
  OnGround side[2];  // left, right
};

// The ground's normal in the body for roll and pitch (deg), from the
// documented rotation: the body rolled by roll then pitched by pitch.
Point ground_normal(double roll_deg, double pitch_deg);

// Both wheels of an axle with mean travel `mean` and each corner's own
// rack, their contact patches on one plane of normal `n`.
Axle solve(const Wheel& left, const Wheel& right, const Point& n, double mean, double rack_left,
           double rack_right);

// One wheel at the corner travel and rack.
bool wheel_on_ground(const Wheel& w, const Point& n, double travel, double rack, OnGround& out);

}  // namespace axle_oracle
