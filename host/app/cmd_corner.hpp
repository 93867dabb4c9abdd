// `kingpin corner`: one wheel of a vehicle file as a corner geometry file.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_corner_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
