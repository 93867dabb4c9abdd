// `kingpin sweep`: exact characteristics over wheel travel, rack travel or
// both, as CSV, a summary and plots.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_sweep_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
