// What the module needs of the whole car to relate its four corners: where
// each corner's frame sits on the body, and how far apart the axles are.
// Given with Module::set_vehicle(); without it (corner files alone) the
// module has no ground plane and sends no RoadCamber or BodyAttitude.
// The host fills it from a vehicle file (host/vehicle/module_vehicle.hpp);
// every value is the vehicle solver's own (vehicle/car.hpp).
#pragma once

#include "can/messages.hpp"
#include "fixed/fixed.hpp"
#include "kinematics/road_plane.hpp"

namespace kingpin::module {

// Where a corner's frame sits on the body (kinematics/road_plane.hpp).
using VehicleCorner = RoadPlacement<fixed::Fixed>;

struct VehicleGeometry {
  VehicleCorner corner[can::kCorners];  // FL, FR, RL, RR
  fixed::Fixed
      axle_spacing;  // front axle x - rear axle x (each the mean of its wheel centres'), mm (> 0)
};

// What the ground plane divides by: the axle spacing and every corner's
// lateral distance positive (Module::set_vehicle refuses a car without).
inline bool usable(const VehicleGeometry& v) {
  for (const VehicleCorner& c : v.corner)
    if (!(c.lateral > fixed::Fixed())) return false;
  return v.axle_spacing > fixed::Fixed();
}

}  // namespace kingpin::module
