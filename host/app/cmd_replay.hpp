// `kingpin replay`: the real-time core run offline over a candump log of
// sensor frames; one CSV row per alignment estimate it sends.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_replay_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
