// The kingpin command line: one subcommand per job.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "common/budget_error.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "common/unreachable_error.hpp"

#ifndef KINGPIN_VERSION
#error "KINGPIN_VERSION comes from CMake"
#endif

namespace {

// The exit status: 0 done, 1 output or other failure, 2 bad input, 3 a
// pose the linkage cannot reach, 4 tables over their accuracy budget.
int run(int argc, char** argv) {
  CLI::App app("kingpin: exact double A-arm suspension kinematics", "kingpin");
  app.set_version_flag("--version", "kingpin " KINGPIN_VERSION);
  kingpin::host::add_commands(app, kingpin::host::CommandMode::run);
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      app.exit(e);
    }
    // Whatever a command printed, it reached standard output or this fails.
    kingpin::host::finish_standard_output();
  } catch (const CLI::ParseError& e) {
    std::cerr << "kingpin: " << e.what() << " (see kingpin --help)\n";
    return 2;
  } catch (const kingpin::host::InputError& e) {
    std::cerr << "kingpin: " << e.what() << '\n';
    return 2;
  } catch (const kingpin::host::UnreachableError& e) {
    std::cerr << "kingpin: " << e.what() << '\n';
    return 3;
  } catch (const kingpin::host::OutputError& e) {
    std::cerr << "kingpin: " << e.what() << '\n';
    return 1;
  } catch (const kingpin::host::BudgetError& e) {
    std::cerr << "kingpin: " << e.what() << '\n';
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "kingpin: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // What run() cannot report (setting up the options themselves failing,
  // or a report failing to print) still ends with a message and status 1.
  try {
    return run(argc, argv);
  } catch (...) {
    (void)std::fputs("kingpin: internal error\n", stderr);  // nothing left to tell a failure to
    return 1;
  }
}
