// The built-in sensor profiles against their documented formulas at
// instants where the sines are worked by hand, and the lap profile's
// structure (left and right rolling opposite, front and rear pitching
// opposite) and amplitudes over a whole lap.
#include <cmath>
#include <string>

#include "common/input_error.hpp"
#include "sensors/sensor_profiles.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::parse_sensor_profile;
using kingpin::host::profile_sample;
using kingpin::host::SensorProfile;
using kingpin::host::SensorSample;

TEST_GROUP(SensorProfiles){};

TEST(SensorProfiles, BumpMovesAllCornersTogetherAt1p5Hz) {
  // A quarter period of 1.5 Hz is 1/6 s: the crest, +30 mm.
  const SensorSample crest = profile_sample(SensorProfile::bump, 1.0 / 6.0);
  for (double v : crest.travel_mm) DOUBLES_EQUAL(30.0, v, 1e-9);
  DOUBLES_EQUAL(0.0, crest.rack_mm, 0.0);
  const SensorSample trough = profile_sample(SensorProfile::bump, 0.5);  // three quarters
  for (double v : trough.travel_mm) DOUBLES_EQUAL(-30.0, v, 1e-9);
  const SensorSample zero = profile_sample(SensorProfile::bump, 2.0);  // three whole periods
  for (double v : zero.travel_mm) DOUBLES_EQUAL(0.0, v, 1e-9);
}

TEST(SensorProfiles, SteerSweepsTheRackAt0p5HzWithoutTravel) {
  DOUBLES_EQUAL(15.0, profile_sample(SensorProfile::steer, 0.5).rack_mm, 1e-9);
  DOUBLES_EQUAL(-15.0, profile_sample(SensorProfile::steer, 1.5).rack_mm, 1e-9);
  DOUBLES_EQUAL(15.0 * std::sqrt(0.5), profile_sample(SensorProfile::steer, 0.25).rack_mm, 1e-9);
  for (double v : profile_sample(SensorProfile::steer, 0.3).travel_mm) DOUBLES_EQUAL(0.0, v, 0.0);
}

TEST(SensorProfiles, LapCombinesHeaveRollPitchAndSteer) {
  // t = 1 s: roll 14 sin(pi/2) = 14, heave 12 sin(2.4 pi), pitch 8 sin(0.8 pi + pi/3).
  const double pi = 3.14159265358979323846;
  const double heave = 12.0 * std::sin(2.4 * pi);
  const double pitch = 8.0 * std::sin(0.8 * pi + pi / 3.0);
  const SensorSample s = profile_sample(SensorProfile::lap, 1.0);
  DOUBLES_EQUAL(heave + pitch + 14.0, s.travel_mm[0], 1e-9);
  DOUBLES_EQUAL(heave + pitch - 14.0, s.travel_mm[1], 1e-9);
  DOUBLES_EQUAL(heave - pitch + 14.0, s.travel_mm[2], 1e-9);
  DOUBLES_EQUAL(heave - pitch - 14.0, s.travel_mm[3], 1e-9);
  DOUBLES_EQUAL(15.0, s.rack_mm, 1e-9);
}

TEST(SensorProfiles, LapStaysInsideRealisticAmplitudes) {
  double max_travel = 0, max_rack = 0, max_roll = 0, max_pitch = 0;
  for (int i = 0; i <= 20000; ++i) {  // 20 s, past the 0.25 Hz period
    const SensorSample s = profile_sample(SensorProfile::lap, i * 0.001);
    for (double v : s.travel_mm) max_travel = std::fmax(max_travel, std::fabs(v));
    max_rack = std::fmax(max_rack, std::fabs(s.rack_mm));
    // Left minus right is twice the roll on both axles; front minus rear
    // four times the pitch.
    DOUBLES_EQUAL(s.travel_mm[0] - s.travel_mm[1], s.travel_mm[2] - s.travel_mm[3], 1e-9);
    max_roll = std::fmax(max_roll, std::fabs(s.travel_mm[0] - s.travel_mm[1]) / 2);
    max_pitch =
        std::fmax(max_pitch,
                  std::fabs(s.travel_mm[0] + s.travel_mm[1] - s.travel_mm[2] - s.travel_mm[3]) / 4);
  }
  CHECK(max_travel <= 40.0);
  CHECK(max_travel > 25.0);  // it does use the travel
  CHECK(max_rack <= 18.0);
  DOUBLES_EQUAL(15.0, max_rack, 1e-3);
  DOUBLES_EQUAL(14.0, max_roll, 1e-3);
  DOUBLES_EQUAL(8.0, max_pitch, 1e-3);
}

TEST(SensorProfiles, NamesAreParsed) {
  CHECK(parse_sensor_profile("bump") == SensorProfile::bump);
  CHECK(parse_sensor_profile("steer") == SensorProfile::steer);
  CHECK(parse_sensor_profile("lap") == SensorProfile::lap);
  CHECK_THROWS(kingpin::host::InputError, parse_sensor_profile("Lap"));
}
