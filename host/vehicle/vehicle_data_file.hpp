// A vehicle file's [vehicle] table (docs/conventions.md, "Vehicle file"):
// wheelbase, CG, brake and drive shares and mounts, rack ratio. Read after
// the axles, which give the wheelbase when it is not typed and say whether
// there is a rack to turn. Every problem is an InputError
// "<file>:<line>: vehicle.<key>: <problem>".
#pragma once

#include "model/toml_fields.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

VehicleData read_vehicle_data(const TomlFields& f, const toml::table& root, const Car& car);

}  // namespace kingpin::host
