// A car cast to its own number type is the same car: every pose it solves
// gives the original's rows bit for bit, whatever the motion.
#include <cstring>
#include <optional>

#include "support/vehicle_cars.hpp"
#include "vehicle/vehicle_pose.hpp"
#include "vehicle/vehicle_record.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::Car;
using kingpin::host::VehicleInputs;
using kingpin::host::VehicleRecord;

namespace {

VehicleRecord solved(const Car& car, const VehicleInputs& in) {
  kingpin::host::VehicleState state = kingpin::host::design_state(car);
  kingpin::host::solve_pose(car, in, state);
  return kingpin::host::record_of(kingpin::host::evaluate(car, 0, in, state));
}

}  // namespace

TEST_GROUP(VehicleCast){};

TEST(VehicleCast, CastToDoubleSolvesTheSamePosesToTheBit) {
  const Car car = vehicle_cars::fs_car();
  const Car copy = car.cast<double>();
  CHECK(copy.path == car.path);
  CHECK(copy.axle(kingpin::host::Axle::rear).present);
  const VehicleInputs poses[] = {
      {0.0, 0.0, 0.0, 0.0}, {15.0, 2.0, 0.0, 0.0}, {-10.0, -1.5, 1.0, 12.0}};
  for (const VehicleInputs& in : poses) {
    const VehicleRecord a = solved(car, in);
    const VehicleRecord b = solved(copy, in);
    int compared = 0;
    for (size_t c = 0; c < a.values().size(); ++c) {
      const std::optional<double>& x = a.values()[c];
      const std::optional<double>& y = b.values()[c];
      CHECK(x.has_value() == y.has_value());
      if (!x || !y) continue;
      CHECK(std::memcmp(&*x, &*y, sizeof(double)) == 0);
      ++compared;
    }
    CHECK(compared > 100);  // every wheel's and axle's columns, not an empty row
  }
}
