#include "app/cli_ranges.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/input_error.hpp"

namespace kingpin::host {
namespace {

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

Range parse_range(const std::string& text, const std::string& option, const char* unit) {
  const size_t colon = text.find(':');
  Range r;
  r.present = true;
  if (colon == std::string::npos || !parse_number(text.substr(0, colon), r.from) ||
      !parse_number(text.substr(colon + 1), r.to))
    throw InputError(option + ": expected FROM:TO in " + unit + " (finite numbers), e.g. " + option +
                     "=-60:60; got '" + text + "'");
  return r;
}

CLI::Validator not_negative() {
  return CLI::Validator(
      [](std::string& text) {
        return text.find('-') != std::string::npos ? "must not be negative, got " + text
                                                   : std::string();
      },
      "N >= 0");
}

// The largest N with (N+1)^inputs <= kMaxGridRows.
int max_grid_steps(int inputs) {
  int n = kMaxGridSteps;
  for (;;) {
    long rows = 1;
    for (int i = 0; i < inputs && rows <= kMaxGridRows; ++i) rows *= n + 1;
    if (rows <= kMaxGridRows) return n;
    --n;
  }
}

void check_steps(int steps, bool grid, int inputs) {
  const int limit = grid ? max_grid_steps(inputs) : kMaxPathSteps;
  if (steps >= 1 && steps <= limit) return;
  std::string with;
  if (grid) with = " with --grid";
  if (grid && limit < kMaxGridSteps)
    with += " over " + std::to_string(inputs) + " inputs ((N+1)^" + std::to_string(inputs) +
            " rows, at most " + std::to_string(kMaxGridRows) + ")";
  throw InputError("--steps: must be between 1 and " + std::to_string(limit) + with + ", got " +
                   std::to_string(steps));
}

}  // namespace kingpin::host
