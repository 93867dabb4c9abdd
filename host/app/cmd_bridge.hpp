// `kingpin bridge`: the core live on a SocketCAN interface.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_bridge_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
