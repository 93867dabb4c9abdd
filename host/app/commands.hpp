// The kingpin command line: every subcommand on one CLI11 app, for main()
// and for the command-line fuzz target (tests/fuzz/fuzz_cli.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_mode.hpp"

namespace kingpin::host {

void add_commands(CLI::App& app, CommandMode mode);

}  // namespace kingpin::host
