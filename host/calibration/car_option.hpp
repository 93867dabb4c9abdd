// The module's tables where a command takes corner files or --car: the
// commands that run the real-time module (bridge, replay).
#pragma once

#include <string>

#include "calibration/module_setup.hpp"

namespace kingpin::host {

// `car` empty: from `files`; else from the vehicle file (with its geometry
// for camber to the road when it has both axles), and `files` must be
// empty (InputError naming both otherwise).
ModuleTables module_tables_from(const std::string& car, const CornerFiles& files);

}  // namespace kingpin::host
