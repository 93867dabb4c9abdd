// The default corner (examples/fs_front.toml) built into the target
// programs, in Q39.24 exactly as the host converts the file: a bare-metal
// image has no file system to read TOML from. unit.GoldenGeometry holds
// both the geometry and the domain to the file, so they cannot drift.
#pragma once

#include "fixed/fixed.hpp"
#include "kinematics/corner_geometry.hpp"
#include "tables/corner_tables.hpp"

namespace default_corner {

// The file it was converted from, relative to the repository root.
inline constexpr const char* kPath = "examples/fs_front.toml";

kingpin::CornerGeometry<kingpin::fixed::Fixed> geometry();

// The file's [tables] domain: travel -60..60 mm, rack -20..20 mm.
kingpin::tables::Domain domain();

}  // namespace default_corner
