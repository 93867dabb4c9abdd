// `kingpin vehicle`: the whole car over heave, roll, pitch and steer, as
// CSV, a summary and plots.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_vehicle_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
