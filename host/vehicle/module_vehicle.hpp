// A vehicle file's car for the real-time module's ground plane
// (module/vehicle_geometry.hpp): each corner's place on the body and the
// axle spacing, the vehicle solver's own numbers (vehicle/car.hpp).
#pragma once

#include <optional>

#include "module/vehicle_geometry.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// None for a car without a rear axle: its pitch cannot be told from the
// travels, so the module gets no ground plane.
std::optional<module::VehicleGeometry> module_vehicle(const Car& car);

}  // namespace kingpin::host
