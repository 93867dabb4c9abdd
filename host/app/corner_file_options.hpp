// --front, --rear, --fr and --rr: the corner geometry files of the commands
// that run the real-time module (bridge, replay), written once.
#pragma once

#include <CLI/CLI.hpp>

#include "calibration/module_setup.hpp"

namespace kingpin::host {

void add_corner_file_options(CLI::App& cmd, CornerFiles& files);

}  // namespace kingpin::host
