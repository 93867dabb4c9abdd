#include "common/format_fixed.hpp"

#include <cmath>
#include <cstdio>

namespace kingpin::host {

std::string format_fixed(double v, int decimals) {
  const char* format = std::fabs(v) >= 1e9 ? "%.*e" : "%.*f";
  const int n = std::snprintf(nullptr, 0, format, decimals, v);
  if (n <= 0) return "?";
  std::string s(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(&s[0], s.size(), format, decimals, v);
  s.resize(static_cast<size_t>(n));
  return s;
}

std::string padded(const std::string& s, int width) {
  const size_t w = static_cast<size_t>(width < 0 ? -width : width);
  if (s.size() >= w) return s;
  const std::string fill(w - s.size(), ' ');
  return width < 0 ? s + fill : fill + s;
}

}  // namespace kingpin::host
