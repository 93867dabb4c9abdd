// The target programs' built-in corner (tests/target/default_geometry) is
// examples/fs_front.toml as the host converts it, geometry and table domain
// alike, so the on-target runs use a real corner and the host can rebuild
// the same tables from the file.
#include "calibration/host_tables.hpp"
#include "common/fixed_convert.hpp"
#include "model/geometry_file.hpp"
#include "target/default_geometry.hpp"
#include "target/lock25_geometry.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(GoldenGeometry){};

namespace {

void check_same(const kingpin::Vec3<kingpin::fixed::Fixed>& a,
                const kingpin::Vec3<kingpin::fixed::Fixed>& b) {
  LONGLONGS_EQUAL(a.x.raw(), b.x.raw());
  LONGLONGS_EQUAL(a.y.raw(), b.y.raw());
  LONGLONGS_EQUAL(a.z.raw(), b.z.raw());
}

// Every field of a corner the target programs build in, bit for bit.
template <typename Corner>
void check_same_corner(const Corner& file, const Corner& built_in) {
  for (const kingpin::PointInfo& p : kingpin::kPoints)
    check_same(file.points.at(p.id), built_in.points.at(p.id));
  check_same(file.spin_axis, built_in.spin_axis);
  check_same(file.rack_axis, built_in.rack_axis);
  LONGLONGS_EQUAL(file.wheel_radius.raw(), built_in.wheel_radius.raw());
  LONGLONGS_EQUAL(file.static_toe_deg.raw(), built_in.static_toe_deg.raw());
  LONGLONGS_EQUAL(file.track.raw(), built_in.track.raw());
  CHECK(file.has_track == built_in.has_track);
  CHECK(file.has_damper == built_in.has_damper);
  CHECK(file.damper_carrier == built_in.damper_carrier);
}

void check_same_domain(const kingpin::tables::Domain& file,
                       const kingpin::tables::Domain& built_in) {
  LONGLONGS_EQUAL(file.travel_min.raw(), built_in.travel_min.raw());
  LONGLONGS_EQUAL(file.travel_max.raw(), built_in.travel_max.raw());
  LONGLONGS_EQUAL(file.rack_min.raw(), built_in.rack_min.raw());
  LONGLONGS_EQUAL(file.rack_max.raw(), built_in.rack_max.raw());
  CHECK(file.steered == built_in.steered);
}

kingpin::host::LoadedCorner default_file() {
  return kingpin::host::load_geometry(std::string(KINGPIN_SOURCE_DIR "/") + default_corner::kPath);
}

}  // namespace

TEST(GoldenGeometry, IsTheDefaultExampleInFixedPoint) {
  check_same_corner(kingpin::host::to_fixed(default_file().design.geometry),
                    default_corner::geometry());
}

TEST(GoldenGeometry, HasTheDefaultExamplesTableDomain) {
  check_same_domain(kingpin::host::table_domain(default_file().design), default_corner::domain());
}

// The benchmark's second corner is its file too.
TEST(GoldenGeometry, TheBenchmarksHardCornerIsItsFile) {
  const kingpin::host::LoadedCorner f =
      kingpin::host::load_geometry(std::string(KINGPIN_SOURCE_DIR "/") + lock25_corner::kPath);
  check_same_corner(kingpin::host::to_fixed(f.design.geometry), lock25_corner::geometry());
  check_same_domain(kingpin::host::table_domain(f.design), lock25_corner::domain());
}
