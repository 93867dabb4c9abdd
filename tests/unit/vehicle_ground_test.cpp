// Under roll and pitch the ground is tilted against the body: each wheel's
// contact patch is its lowest point along the ground's normal, both of an
// axle lie on that ground, and scrub and trail (body-axis and heading) are
// measured in it. Against the independent whole-axle oracle
// (support/axle_oracle.hpp, after the review's Python solver), and the
// review's own figure: the FS car's front left trail at 2 deg of pitch is
// 7.40 mm, down from 13.41 (it read 15.39 against the body's design
// ground).
#include <cmath>
#include <string>

#include "support/axle_oracle.hpp"
#include "support/vehicle_cars.hpp"
#include "vehicle/vehicle_pose.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::Axle;
using kingpin::host::Car;
using kingpin::host::VehicleInputs;
using kingpin::host::VehicleRecord;
using vehicle_cars::at;

namespace {

axle_oracle::Wheel wheel_of(const kingpin::host::CornerModel& m) {
  return {m.design.geometry, m.side, m.lateral, m.forward, m.ground_offset};
}

VehicleRecord solved(const Car& car, const VehicleInputs& in) {
  kingpin::host::VehicleState state = kingpin::host::design_state(car);
  kingpin::host::solve_pose(car, in, state);
  return kingpin::host::record_of(kingpin::host::evaluate(car, 0, in, state));
}

// Every ground-relative column of both axles' wheels, and their travels,
// equal the oracle's at `in`.
void check_against_oracle(const Car& car, const VehicleInputs& in) {
  const VehicleRecord r = solved(car, in);
  const axle_oracle::Point n = axle_oracle::ground_normal(in.roll_deg, in.pitch_deg);
  const char* const prefixes[2][2] = {{"fl_", "fr_"}, {"rl_", "rr_"}};
  for (Axle a : {Axle::front, Axle::rear}) {
    const kingpin::host::AxleModel& axle = car.axle(a);
    // The documented mean travel: heave + (x_axle - x_cg) tan(pitch).
    const double mean = in.heave_mm + (axle.x - car.cg_x()) * std::tan(in.pitch_deg * M_PI / 180.0);
    const double rack = a == Axle::front ? in.rack_mm : 0.0;
    const axle_oracle::Axle o = axle_oracle::solve(wheel_of(axle.side[0]), wheel_of(axle.side[1]),
                                                   n, mean, rack, 0.0 - rack);
    CHECK(o.solved);
    for (int s = 0; s < 2; ++s) {
      const std::string p = prefixes[static_cast<int>(a)][s];
      const axle_oracle::OnGround& w = o.side[s];
      const auto near = [&](const char* column, double want, double tolerance) {
        DOUBLES_EQUAL_TEXT(want, *at(r, p + column), tolerance, (p + column).c_str());
      };
      near("travel_mm", w.travel, 1e-6);
      near("cp_x", w.contact_patch.x, 1e-6);
      near("cp_y", w.contact_patch.y, 1e-6);
      near("cp_z", w.contact_patch.z, 1e-6);
      near("scrub_mm", w.scrub, 1e-6);
      near("trail_mm", w.trail, 1e-6);
      near("scrub_heading_mm", w.scrub_heading, 1e-6);
      near("trail_heading_mm", w.trail_heading, 1e-6);
      near("camber_ground_deg", w.camber_ground_deg, 1e-7);
    }
  }
}

}  // namespace

TEST_GROUP(VehicleGround){};

TEST(VehicleGround, PitchTrailIsMeasuredOnTheTiltedGround) {
  const Car car = vehicle_cars::fs_car();
  VehicleInputs in;
  DOUBLES_EQUAL(13.414634, *at(solved(car, in), "fl_trail_mm"), 1e-6);
  in.pitch_deg = 2.0;
  DOUBLES_EQUAL(7.40, *at(solved(car, in), "fl_trail_mm"), 0.005);
  check_against_oracle(car, in);
  in.pitch_deg = -2.0;
  check_against_oracle(car, in);
}

TEST(VehicleGround, RollScrubIsMeasuredOnTheTiltedGround) {
  const Car car = vehicle_cars::fs_car();
  VehicleInputs in;
  in.roll_deg = 3.0;
  check_against_oracle(car, in);
  in.roll_deg = -2.0;
  in.rack_mm = 15.0;
  check_against_oracle(car, in);
}

TEST(VehicleGround, EveryInputTogether) {
  const Car car = vehicle_cars::fs_car();
  VehicleInputs in;
  in.heave_mm = 10.0;
  in.roll_deg = 2.0;
  in.pitch_deg = 1.0;
  in.rack_mm = 7.0;
  check_against_oracle(car, in);
  in.heave_mm = -15.0;
  in.roll_deg = -3.0;
  in.pitch_deg = -1.5;
  in.rack_mm = -12.0;
  check_against_oracle(car, in);
}
