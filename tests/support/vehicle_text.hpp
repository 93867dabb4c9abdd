// Vehicle files for the tests, written as a user would: a left corner given
// in its corner frame (X outboard, Y up, Z forward, origin at the contact
// patch) is placed on the car at half the track to the left and `x` forward
// of the origin, in the ISO frame or any other signed permutation, and
// written out as TOML text for parse_car().
#pragma once

#include <string>

#include "kinematics/corner_geometry.hpp"

namespace vehicle_text {

struct Axle {
  kingpin::CornerGeometry<double> left;  // corner frame; has_rack: a [rack] table
  double camber_deg = 0.0;
  double toe_deg = 0.0;
  double x = 0.0;  // body x of the contact patch
  double half_track = 600.0;
  bool rack = false;
  bool mirror_right_explicitly = false;  // write [AXLE.right.*] as the mirrored values
};

// A file frame: which file axis and sign is forward, left, up; `ground`
// the ground's coordinate on the up axis.
struct Frame {
  const char* forward = "+x";
  const char* left = "+y";
  const char* up = "+z";
  double ground = 0.0;
};

// `vehicle`: the body of the [vehicle] table.
std::string vehicle_toml(const Axle& front, const Axle* rear, const std::string& vehicle,
                         const Frame& frame = Frame());

// A point of the body frame (x forward, y left, z up from the ground)
// written in `frame`'s coordinates.
kingpin::Vec3<double> in_frame(const kingpin::Vec3<double>& body, const Frame& frame);

}  // namespace vehicle_text
