#include "app/cli_ranges.hpp"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>

#include "common/input_error.hpp"

namespace kingpin::host {
namespace {

// A number as strtod reads it, whole; why not otherwise.
enum class Number { ok, unreadable, too_large, too_small };

Number parse_number(const std::string& s, double& out) {
  if (s.empty()) return Number::unreadable;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || std::isnan(out)) return Number::unreadable;
  if (std::isinf(out) || (errno == ERANGE && std::fabs(out) > 1.0)) return Number::too_large;
  // Underflow: a nonzero value below the smallest normal double (glibc
  // says ERANGE for it), which no computation downstream keeps exactly.
  if (errno == ERANGE || (out != 0.0 && std::fabs(out) < DBL_MIN)) return Number::too_small;
  return Number::ok;
}

[[noreturn]] void refuse(const std::string& option, const char* unit, const std::string& text,
                         const std::string& why) {
  throw InputError(option + ": expected FROM:TO in " + unit + ", e.g. " + option +
                   "=-60:60; got '" + text + "': " + why);
}

void check_number(Number n, const std::string& value, const std::string& option, const char* unit,
                  const std::string& text) {
  switch (n) {
    case Number::ok:
      return;
    case Number::unreadable:
      refuse(option, unit, text, "'" + value + "' is not a number");
    case Number::too_large:
      refuse(option, unit, text, "'" + value + "' is too large to compute with (beyond 1.8e308)");
    case Number::too_small:
      refuse(option, unit, text,
             "'" + value +
                 "' is too close to zero to compute with (below 2.2e-308 in magnitude); write 0");
  }
}

}  // namespace

Range parse_range(const std::string& text, const std::string& option, const char* unit) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) refuse(option, unit, text, "no ':' between FROM and TO");
  Range r;
  const std::string from = text.substr(0, colon), to = text.substr(colon + 1);
  check_number(parse_number(from, r.from), from, option, unit, text);
  check_number(parse_number(to, r.to), to, option, unit, text);
  // Every row's value is FROM + (TO - FROM) * i / N: finite while TO - FROM is.
  if (!std::isfinite(r.to - r.from))
    refuse(option, unit, text, "TO - FROM is too large to compute with (beyond 1.8e308)");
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

CLI::Validator output_path() {
  return CLI::Validator(
      [](std::string& text) {
        return text.empty() ? std::string("the file name is empty (write - for standard output)")
                            : std::string();
      },
      "FILE or - (standard output)");
}

void check_summary_output(const std::string& output, bool summary) {
  if (summary && output == "-")
    throw InputError(
        "-o -: with --summary, standard output carries the summary; give -o a file for the CSV");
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
