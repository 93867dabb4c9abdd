// Parsing of command-line values shared by the subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "common/range.hpp"

namespace kingpin::host {

// "FROM:TO" in `unit` (e.g. "-60:60"); InputError naming `option` otherwise.
Range parse_range(const std::string& text, const std::string& option, const char* unit = "mm");

// For unsigned options: CLI11 would take "-1" as 2^64 - 1.
CLI::Validator not_negative();

// For an output file option (-o FILE): an empty name is refused; "-" is
// standard output, as when the option is not given.
CLI::Validator output_path();
inline bool is_standard_output(const std::string& output) {
  return output.empty() || output == "-";
}
// InputError unless -o OUTPUT can share standard output with --summary.
void check_summary_output(const std::string& output, bool summary);

// --steps N, as every sweeping command takes it: 1..kMaxPathSteps rows
// along a path; with --grid over `inputs` ranges (N+1)^inputs rows, N at
// most kMaxGridSteps and the rows no more than kMaxGridRows (the grid of
// two inputs at kMaxGridSteps). InputError "--steps: ..." otherwise.
inline constexpr int kMaxPathSteps = 1000000;
inline constexpr int kMaxGridSteps = 1000;
inline constexpr long kMaxGridRows = (kMaxGridSteps + 1L) * (kMaxGridSteps + 1L);
void check_steps(int steps, bool grid, int inputs);

}  // namespace kingpin::host
