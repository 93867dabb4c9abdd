// `kingpin tables`: build a corner's real-time tables, report their grid,
// storage and worst error against the exact solver, and emit them as a
// constexpr C++ header for ROM.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_tables_command(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
