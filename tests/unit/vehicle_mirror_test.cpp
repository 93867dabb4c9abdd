// Left and right: without right-side tables the right wheels are the left
// ones mirrored about the car's centre plane; writing that mirror image out
// as [front.right.*] / [rear.right.*] gives the same bits; and rolling the
// other way swaps the sides exactly.
#include <cmath>
#include <cstring>
#include <string>

#include "support/vehicle_cars.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::Car;
using kingpin::host::CornerId;
using kingpin::host::vehicle_columns;
using kingpin::host::VehicleRecord;
using kingpin::host::VehicleRequest;
using vehicle_cars::at;

namespace {

bool bits_equal(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || std::memcmp(&*a, &*b, sizeof(double)) == 0;
}

Car built(bool explicit_right) {
  vehicle_text::Axle front = vehicle_cars::fs_front_axle();
  vehicle_text::Axle rear = vehicle_cars::rear_like_axle();
  front.mirror_right_explicitly = explicit_right;
  rear.mirror_right_explicitly = explicit_right;
  return vehicle_cars::parse(vehicle_text::vehicle_toml(front, &rear, vehicle_cars::kVehicleData));
}

VehicleRequest roll_to(double deg) {
  VehicleRequest q;
  q.roll = kingpin::host::Range{0.0, deg};
  q.heave = kingpin::host::Range{0.0, 8.0};
  q.steps = 6;
  return q;
}

}  // namespace

TEST_GROUP(VehicleMirror){};

TEST(VehicleMirror, RightIsTheMirroredLeft) {
  const Car car = built(false);
  for (kingpin::host::Axle a : {kingpin::host::Axle::front, kingpin::host::Axle::rear}) {
    const kingpin::host::CornerModel& l = car.axle(a).side[0];
    const kingpin::host::CornerModel& r = car.axle(a).side[1];
    CHECK(r.mirrored);
    CHECK(!l.mirrored);
    const kingpin::Hardpoints<double>& lp = l.design.geometry.points;
    const kingpin::Hardpoints<double>& rp = r.design.geometry.points;
    for (int i = 0; i < kingpin::kHardpointCount; ++i)
      CHECK(std::memcmp(&lp.point[i], &rp.point[i], sizeof(kingpin::Vec3<double>)) == 0);
    CHECK(l.lateral == r.lateral && l.forward == r.forward);
    CHECK(l.side == 1.0 && r.side == -1.0);
  }
  // The contact patches: mirror images, the track between them.
  const kingpin::Vec3<double> fl = car.contact_patch(CornerId::fl);
  const kingpin::Vec3<double> fr = car.contact_patch(CornerId::fr);
  DOUBLES_EQUAL(fl.x, fr.x, 0.0);
  DOUBLES_EQUAL(-fl.y, fr.y, 0.0);
  DOUBLES_EQUAL(1200.0, car.track(kingpin::host::Axle::front), 1e-9);
  DOUBLES_EQUAL(fl.y - fr.y, car.track(kingpin::host::Axle::front), 1e-12);
}

TEST(VehicleMirror, ExplicitlyMirroredRightGivesTheSameBits) {
  const Car implicit = built(false);
  const Car explicit_right = built(true);
  CHECK(!explicit_right.corner(CornerId::fr).mirrored);
  VehicleRequest q = roll_to(3.0);
  q.rack = kingpin::host::Range{-15.0, 15.0};
  q.pitch = kingpin::host::Range{-1.0, 1.0};
  const std::vector<VehicleRecord> a = vehicle_cars::run(implicit, q);
  const std::vector<VehicleRecord> b = vehicle_cars::run(explicit_right, q);
  CHECK(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t c = 0; c < a[i].values().size(); ++c)
      CHECK(bits_equal(a[i].values()[c], b[i].values()[c]));
}

// Roll one way and the other: each left wheel's row is the right wheel's of
// the other run, bit for bit; the roll centre's lateral position turns sign.
TEST(VehicleMirror, RollTheOtherWaySwapsTheSides) {
  const Car car = built(false);
  const std::vector<VehicleRecord> pos = vehicle_cars::run(car, roll_to(3.0));
  const std::vector<VehicleRecord> neg = vehicle_cars::run(car, roll_to(-3.0));
  const std::pair<const char*, const char*> pairs[] = {{"fl_", "fr_"}, {"rl_", "rr_"}};
  for (size_t i = 0; i < pos.size(); ++i) {
    for (const auto& [l, r] : pairs)
      for (const std::string& name : vehicle_columns()) {
        if (name.rfind(l, 0) != 0) continue;
        const std::string other = r + name.substr(3);
        CHECK_TEXT(bits_equal(at(pos[i], name), at(neg[i], other)),
                   (name + " row " + std::to_string(i)).c_str());
        CHECK(bits_equal(at(pos[i], other), at(neg[i], name)));
      }
    for (const char* axle : {"front_", "rear_"}) {
      const std::string p = axle;
      DOUBLES_EQUAL(*at(pos[i], p + "rc_height_mm"), *at(neg[i], p + "rc_height_mm"), 1e-9);
      DOUBLES_EQUAL(*at(pos[i], p + "rc_lateral_mm"), -*at(neg[i], p + "rc_lateral_mm"), 1e-9);
      DOUBLES_EQUAL(*at(pos[i], p + "track_mm"), *at(neg[i], p + "track_mm"), 1e-9);
    }
    DOUBLES_EQUAL(*at(pos[i], "front_anti_dive_pct"), *at(neg[i], "front_anti_dive_pct"), 1e-9);
    if (i > 0) CHECK(*at(pos[i], "front_rc_lateral_mm") > 1.0);  // it does move sideways
  }
}
