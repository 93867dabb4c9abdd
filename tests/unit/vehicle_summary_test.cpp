// --summary's gradients at design against finite differences made apart
// from it: +-0.05 of each input around design from separate vehicle runs
// (error ~h^2/6 times the third derivative, far inside the tolerance).
#include <cmath>
#include <string>

#include "support/vehicle_cars.hpp"
#include "vehicle/vehicle_summary.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::Range;
using kingpin::host::VehicleRecord;
using kingpin::host::VehicleRequest;
using vehicle_cars::at;

TEST_GROUP(VehicleSummary){};

TEST(VehicleSummary, GradientsAreTheSlopeAtDesign) {
  const kingpin::host::Car car = vehicle_cars::fs_car();
  VehicleRequest q;
  q.heave = kingpin::host::Range{-20.0, 20.0};
  q.roll = kingpin::host::Range{-2.0, 2.0};
  q.steer = kingpin::host::Range{-60.0, 60.0};
  const kingpin::host::VehicleDesignPoint p = kingpin::host::vehicle_design_point(car, q);
  CHECK(p.slopes.size() == 3);
  STRCMP_EQUAL("per mm heave", p.slopes[0].per.c_str());
  STRCMP_EQUAL("per deg roll", p.slopes[1].per.c_str());
  STRCMP_EQUAL("per deg steering", p.slopes[2].per.c_str());
  std::optional<Range> VehicleRequest::*const inputs[] = {
      &VehicleRequest::heave, &VehicleRequest::roll, &VehicleRequest::steer};
  const char* const columns[] = {
      "fl_camber_deg",  "fr_camber_ground_deg", "fl_toe_deg",          "rr_toe_deg",
      "fl_steer_deg",   "front_rc_height_mm",   "front_rc_lateral_mm", "rear_rc_lateral_mm",
      "front_track_mm", "front_anti_dive_pct",  "rl_motion_ratio"};
  for (int i = 0; i < 3; ++i) {
    VehicleRequest fd;
    fd.*inputs[i] = kingpin::host::Range{-0.05, 0.05};
    fd.steps = 2;
    const std::vector<VehicleRecord> three = vehicle_cars::run(car, fd);
    for (const char* c : columns) {
      const double slope = (*at(three[2], c) - *at(three[0], c)) / 0.1;
      DOUBLES_EQUAL_TEXT(slope, *at(p.slopes[static_cast<size_t>(i)].slope, c),
                         1e-6 + 1e-4 * std::fabs(slope),
                         (std::string(c) + " " + p.slopes[static_cast<size_t>(i)].per).c_str());
      DOUBLES_EQUAL(*at(three[1], c), *at(p.value, c), 1e-9 * (1.0 + std::fabs(*at(three[1], c))));
    }
  }
  // Ackermann % does not exist straight ahead, nor its slope there.
  CHECK(!at(p.value, "front_ackermann_pct").has_value());
  CHECK(!at(p.slopes[2].slope, "front_ackermann_pct").has_value());
}
