// A vehicle file's wheels for the real-time module (bridge, replay): each
// corner's geometry in the left-hand convention the module's tables take.
// A mirrored right wheel shares its left's tables, as --front alone does.
#pragma once

#include "calibration/module_setup.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

CornerGeometries module_geometries(const Car& car);

}  // namespace kingpin::host
