// `kingpin vehicle`'s rows as its CSV's columns (vehicle/vehicle_columns.hpp,
// docs/conventions.md): the inputs; per wheel every wheel column of the
// corner registry, as that wheel's corner reports it; per axle the roll
// centre, track, Ackermann and anti-geometry. Empty where undefined (and
// for an axle the car does not have).
#pragma once

#include <vector>

#include "vehicle/vehicle_columns.hpp"
#include "vehicle/vehicle_pose.hpp"

namespace kingpin::host {

// The row of the solved pose `row`.
VehicleRecord record_of(const VehicleRow& row);
// record_of() of each row, in order.
std::vector<VehicleRecord> records_of(const std::vector<VehicleRow>& rows);

}  // namespace kingpin::host
