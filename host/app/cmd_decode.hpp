// `kingpin decode`: a candump log to CSV through a DBC file.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_decode_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
