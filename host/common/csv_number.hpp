// How every CSV of kingpin's writes a number: ten significant digits (1e-7
// mm at a metre, 1e-9 deg at a degree), integers as integers, never "-0".
#pragma once

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace kingpin::host {

// On the hot path of every CSV row: a stack buffer, no allocation. "%.10g"
// of any double is at most 17 characters ("-1.234567891e-308"), so `buf`
// always holds it; a result that does not fit would be a C library bug.
inline void append_csv_number(std::string& line, double v) {
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, "%.10g", v == 0.0 ? 0.0 : v);
  if (n < 0 || static_cast<size_t>(n) >= sizeof buf)
    throw std::logic_error("append_csv_number: snprintf");
  line.append(buf, static_cast<size_t>(n));
}

}  // namespace kingpin::host
