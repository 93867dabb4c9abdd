// A vehicle file's car for the real-time module's ground plane
// (module/vehicle_geometry.hpp): each corner's place on the body and the
// axle spacing, the vehicle solver's own numbers (vehicle/car.hpp).
#pragma once

#include <optional>

#include "calibration/module_setup.hpp"
#include "module/vehicle_geometry.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// None for a car without a rear axle: its pitch cannot be told from the
// travels, so the module gets no ground plane.
std::optional<module::VehicleGeometry> module_vehicle(const Car& car);

// Gives `tables` (the car's four corners) the car's geometry when it has
// one, and folds it into their GeometryId (module::vehicle_id), so that
// ModuleStatus tells apart cars whose corners match but whose tracks or
// wheelbase differ. InputError naming the file if the plane could not use
// it (module::usable).
void attach_vehicle(ModuleTables& tables, const Car& car);

// The module's tables for the car's four wheels, with its geometry attached
// as above: what `--car` gives bridge and replay.
ModuleTables car_module_tables(const Car& car);

}  // namespace kingpin::host
