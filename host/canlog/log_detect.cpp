#include "canlog/log_formats.hpp"
#include "canlog/log_text.hpp"

namespace kingpin::host {

LogFormat detect_log_format(std::string_view line) {
  std::string_view f[4];
  const size_t n = split_fields(line, f, 4);
  if (n == 0 || f[0].front() == '#') return LogFormat::unknown;  // blank, or a candump comment
  if (f[0] == "date" || f[0] == "base" || f[0] == "Begin" || f[0].substr(0, 2) == "//" ||
      (n >= 3 && f[0] == "no" && f[1] == "internal") ||
      (n >= 2 && f[0] == "internal" && f[1] == "events"))
    return LogFormat::vector_asc;
  // "(TIME) IFACE ID#DATA" is candump -l; "(TIME) IFACE ID [LEN] ..." (or no
  // time) candump's output; a bare number first, an ASC body without header.
  if (f[0].front() == '(') {
    if (f[0].back() == ')' && n >= 3 && f[2].find('#') != std::string_view::npos)
      return LogFormat::candump_log;
    return LogFormat::candump_output;
  }
  uint64_t us = 0;
  if (parse_seconds(f[0], true, us)) return LogFormat::vector_asc;
  return LogFormat::candump_output;
}

}  // namespace kingpin::host
