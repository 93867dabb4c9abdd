// A corner design stands apart from its file: it converts to another number
// type and back unchanged, and the core builds its linkage from the design
// alone, with no source map.
#include "model/corner_design.hpp"
#include "common/math_double.hpp"
#include "kinematics/make_linkage.hpp"
#include "model/geometry_file.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(CornerDesign){};

namespace {

kingpin::host::CornerDesign fs_front() {
  return kingpin::host::load_geometry(KINGPIN_SOURCE_DIR "/examples/fs_front.toml").design;
}

void check_same(const kingpin::Vec3<double>& a, const kingpin::Vec3<double>& b) {
  CHECK(a.x == b.x && a.y == b.y && a.z == b.z);
}

}  // namespace

// double -> long double -> double is exact for every number of the design.
TEST(CornerDesign, CastsToAWiderTypeAndBackUnchanged) {
  const kingpin::host::CornerDesign d = fs_front();
  const kingpin::host::CornerDesign back = d.cast<long double>().cast<double>();
  for (const kingpin::PointInfo& p : kingpin::kPoints)
    check_same(back.geometry.points.at(p.id), d.geometry.points.at(p.id));
  check_same(back.geometry.spin_axis, d.geometry.spin_axis);
  check_same(back.geometry.rack_axis, d.geometry.rack_axis);
  check_same(back.rack_axis_given, d.rack_axis_given);
  CHECK(back.geometry.wheel_radius == d.geometry.wheel_radius);
  CHECK(back.geometry.track == d.geometry.track && back.geometry.has_track == d.geometry.has_track);
  CHECK(back.geometry.has_damper == d.geometry.has_damper);
  CHECK(back.geometry.damper_carrier == d.geometry.damper_carrier);
  CHECK(back.static_camber_deg == d.static_camber_deg && back.steered == d.steered);
  CHECK(d.table_travel && d.table_rack && back.table_travel && back.table_rack);
  CHECK(back.table_travel->min == d.table_travel->min && back.table_rack->max == d.table_rack->max);
  CHECK(back.sensor == d.sensor);
}

// A design no file holds (here: one hard point moved, as an optimiser
// would) is solved as it is.
TEST(CornerDesign, AMovedPointNeedsNoFile) {
  kingpin::host::CornerDesign d = fs_front();
  d.geometry.points.at(kingpin::PointId::upper_front).y += 5.0;
  kingpin::Linkage<double> k{};
  LONGS_EQUAL(static_cast<int>(kingpin::GeometryFault::none),
              static_cast<int>(kingpin::make_linkage(d.geometry, k).fault));
  CHECK(k.geometry.points.at(kingpin::PointId::upper_front).y ==
        d.geometry.points.at(kingpin::PointId::upper_front).y);
}
