// The vehicle file's [frame]: which of its axes, with which sign, points
// forward, left and up (ISO 8855 by default; SAE J670, Lotus or any other
// signed permutation the user states), and where the ground is. kingpin
// works in the ISO 8855 body frame: x forward, y left, z up, with its origin
// on the design ground below the file's origin; the file's points reach a
// wheel's corner frame through the signed permutation corner_map() builds
// from this.
#pragma once

#include <string>

#include "model/toml_fields.hpp"

namespace kingpin::host {

struct VehicleFrame {
  // For forward, left and up in turn: the file's axis (0 x, 1 y, 2 z) and
  // its sign.
  int axis[3] = {0, 1, 2};
  double sign[3] = {1.0, 1.0, 1.0};
  // The ground's coordinate on the file's `up` axis, as the file writes it
  // (0: the origin on the ground).
  double ground = 0.0;

  // "+x", "-z", ... of axis `role` (0 forward, 1 left, 2 up), as the file
  // names it.
  std::string name(int role) const;
};

// "+x" -> (0, +1) and so on; false for anything else.
bool parse_axis(const std::string& text, int& axis, double& sign);

// The file's [frame] table (ISO 8855 on the ground without it); InputError
// "<file>:<line>: frame.<key>: ..." for anything but a signed permutation.
VehicleFrame read_frame(const TomlFields& f, const toml::table& root);

// The map from the file's coordinates to a corner's un-shifted frame: X the
// outboard (left, or for the right side right) coordinate, Y the height
// above the ground, Z forward. `side`: +1 left, -1 right.
PointMap corner_map(const VehicleFrame& frame, double side);

}  // namespace kingpin::host
