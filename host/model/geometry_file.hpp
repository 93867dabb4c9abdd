// Reading one corner's geometry from TOML (schema in docs/conventions.md and
// examples/). Every problem is an InputError whose one-line message names the
// file, line, key and problem.
#pragma once

#include <string>
#include <string_view>

#include "kinematics/corner_geometry.hpp"
#include "kinematics/linkage.hpp"
#include "common/math_double.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::host {

// An optional [min, max] interval in mm.
struct Interval {
  bool present = false;
  double min = 0.0;
  double max = 0.0;
};

// How the points of a file's tables become the corner's: each coordinate
// of the result is a signed coordinate of the point as given, less a shift
// (directions are not shifted). The identity for a corner file; a vehicle
// file's axle tables are re-framed by it (vehicle/).
struct PointMap {
  int axis[3] = {0, 1, 2};          // which given coordinate becomes x, y, z
  double sign[3] = {1.0, 1.0, 1.0};
  Vec3<double> shift = {0.0, 0.0, 0.0};

  Vec3<double> direction(const Vec3<double>& v) const {
    const double c[3] = {v.x, v.y, v.z};
    return {sign[0] * c[axis[0]], sign[1] * c[axis[1]], sign[2] * c[axis[2]]};
  }
  Vec3<double> point(const Vec3<double>& v) const { return direction(v) - shift; }
};

struct GeometryFile {
  std::string path;
  // All zero but the rack axis, +X until a [rack] table says otherwise.
  CornerGeometry<double> corner{{}, {}, 0.0, 0.0, {1.0, 0.0, 0.0}, false, 0.0, false, Body::lower_arm};
  double static_camber_deg = 0.0;
  bool has_rack_table = false;  // [rack] given: a steered corner
  Vec3<double> rack_axis_given = {1.0, 0.0, 0.0};  // rack.axis as given (re-framed), before normalising
  Interval table_travel;        // [tables] travel
  Interval table_rack;          // [tables] rack
  // [sensor] kind: what the corner's RideHeight Travel signal measures.
  tables::TravelInput sensor = tables::TravelInput::wheel_travel;
  int sensor_line = 0;
  // Source line of each point's key, by PointId, for geometric error reports.
  int point_line[kPointCount] = {};
  int radius_line = 0;
  int rack_axis_line = 0;
  // Where the keys of the points, the damper, the wheel and the sensor
  // live: "" in a corner file, "front." or "front.right." in a vehicle file;
  // and what a geometric error adds (e.g. which corner a mirrored table was
  // for).
  std::string hardpoints_prefix;
  std::string damper_prefix;
  std::string wheel_prefix;
  std::string sensor_prefix;
  std::string fault_note;
};

// Parses `text` as if read from `path`.
GeometryFile parse_geometry(std::string_view text, const std::string& path);

// Reads and parses the file at `path`.
GeometryFile load_geometry(const std::string& path);

// The solver's model of the corner; InputError when the design cannot be
// solved (coincident points, ball joint on its axis, ...).
Linkage<double> build_linkage(const GeometryFile& file);

// Both in one step.
Linkage<double> load_linkage(const std::string& path);

}  // namespace kingpin::host
