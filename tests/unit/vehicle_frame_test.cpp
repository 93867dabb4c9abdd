// The vehicle frame: one car written in ISO 8855, SAE J670, Lotus's frame
// and a left-handed frame gives the same results to the bit; a frame that
// is not a signed permutation is refused, naming the key and line.
#include <cmath>
#include <cstring>
#include <string>

#include "common/input_error.hpp"
#include "support/vehicle_cars.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::VehicleRecord;
using kingpin::host::VehicleRequest;

namespace {

std::vector<VehicleRecord> rows_in(const vehicle_text::Frame& frame) {
  const vehicle_text::Axle front = vehicle_cars::fs_front_axle();
  const vehicle_text::Axle rear = vehicle_cars::rear_like_axle();
  const kingpin::host::Car car = vehicle_cars::parse(
      vehicle_text::vehicle_toml(front, &rear, vehicle_cars::kVehicleData, frame));
  VehicleRequest q;
  q.heave = kingpin::host::Range{-10.0, 10.0};
  q.roll = kingpin::host::Range{-2.0, 2.0};
  q.pitch = kingpin::host::Range{-1.0, 1.0};
  q.rack = kingpin::host::Range{-10.0, 10.0};
  q.steps = 4;
  return vehicle_cars::run(car, q);
}

bool same_bits(const std::vector<VehicleRecord>& a, const std::vector<VehicleRecord>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t c = 0; c < a[i].values().size(); ++c) {
      const std::optional<double>& x = a[i].values()[c];
      const std::optional<double>& y = b[i].values()[c];
      if (x.has_value() != y.has_value()) return false;
      if (x && std::memcmp(&*x, &*y, sizeof(double)) != 0) return false;
    }
  return true;
}

std::string error_of(const std::string& text) {
  try {
    vehicle_cars::parse(text);
  } catch (const kingpin::host::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_GROUP(VehicleFrame){};

TEST(VehicleFrame, IsoSaeLotusAndLeftHandedFramesAgree) {
  const std::vector<VehicleRecord> iso = rows_in({"+x", "+y", "+z", 0.0});
  CHECK(iso.size() == 5);
  CHECK(vehicle_cars::at(iso[1], "fl_camber_ground_deg").has_value());
  // SAE J670: x forward, y right, z down.
  CHECK(same_bits(iso, rows_in({"+x", "-y", "-z", 0.0})));
  // Lotus: x rearward, y right, z up.
  CHECK(same_bits(iso, rows_in({"-x", "-y", "+z", 0.0})));
  // Left-handed: x left, y forward, z up.
  CHECK(same_bits(iso, rows_in({"+y", "+x", "+z", 0.0})));
}

// [frame] ground: the origin off the ground (SAE with the origin 300 mm up,
// so the ground at z = +300; Lotus 100 mm below it). The same car, to the
// rounding of the shifted coordinates as typed.
TEST(VehicleFrame, GroundAnywhereOnTheUpAxis) {
  const std::vector<VehicleRecord> iso = rows_in({"+x", "+y", "+z", 0.0});
  for (const vehicle_text::Frame& f : {vehicle_text::Frame{"+x", "-y", "-z", 300.0},
                                       vehicle_text::Frame{"-x", "-y", "+z", -100.0}}) {
    const std::vector<VehicleRecord> other = rows_in(f);
    CHECK(other.size() == iso.size());
    for (size_t i = 0; i < iso.size(); ++i)
      for (size_t c = 0; c < iso[i].values().size(); ++c) {
        const std::optional<double>& x = iso[i].values()[c];
        const std::optional<double>& y = other[i].values()[c];
        CHECK(x.has_value() == y.has_value());
        if (x && kingpin::host::vehicle_columns()[c].find("iterations") == std::string::npos)
          DOUBLES_EQUAL(*x, *y, 1e-9 * (1.0 + std::fabs(*x)));
      }
  }
}

TEST(VehicleFrame, NotASignedPermutation) {
  const vehicle_text::Axle front = vehicle_cars::fs_front_axle();
  const std::string iso = vehicle_text::vehicle_toml(
      front, nullptr, std::string(vehicle_cars::kVehicleData) + "wheelbase = 1550.0\n");
  CHECK(error_of(iso).empty());
  std::string same = iso;
  same.replace(same.find("left = \"+y\""), 11, "left = \"+x\"");
  STRCMP_CONTAINS("test.toml:3: frame.left: \"+x\" is the axis frame.forward already names",
                  error_of(same).c_str());
  std::string unsigned_axis = iso;
  unsigned_axis.replace(unsigned_axis.find("up = \"+z\""), 9, "up = \"z\"");
  STRCMP_CONTAINS("test.toml:4: frame.up: expected \"+x\"", error_of(unsigned_axis).c_str());
}
