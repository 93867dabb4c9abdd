// `kingpin sensors`: simulated ride-height and rack sensors, to a candump
// log or live on SocketCAN, with fault injection for testing receivers.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_sensors_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
