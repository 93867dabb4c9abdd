// One axle of a vehicle file: [front] or [rear] with the left side's
// tables (the keys of a corner file, in the vehicle frame) and the right
// side's own under [AXLE.right] where given, else the left's mirrored.
// Each wheel becomes a corner placed on the body (car.hpp), its hard points
// all on its side of the centre plane; the axle's track comes from its
// contact patches. [AXLE.sensor] is both wheels' [sensor], [AXLE.right.sensor]
// the right's own. Every problem is an InputError
// "<file>:<line>: <key>: <problem>".
#pragma once

#include <string>

#include "model/toml_fields.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// Not present when the file has no such axle (the front is required).
AxleModel read_axle(const std::string& path, const VehicleFrame& frame, const toml::table& root,
                    Axle axle);

}  // namespace kingpin::host
