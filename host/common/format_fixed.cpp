#include "common/format_fixed.hpp"

#include <cmath>
#include <cstdio>

namespace kingpin::host {

std::string format_fixed(double v, int decimals) {
  const char* format = std::fabs(v) >= 1e9 ? "%.*e" : "%.*f";
  const int n = std::snprintf(nullptr, 0, format, decimals, v);
  if (n <= 0) return "?";
  std::string s(static_cast<size_t>(n) + 1, '\0');
  if (std::snprintf(&s[0], s.size(), format, decimals, v) != n) return "?";
  s.resize(static_cast<size_t>(n));
  return s;
}

std::string padded(const std::string& s, int width) {
  const size_t w = static_cast<size_t>(width < 0 ? -width : width);
  if (s.size() >= w) return s;
  const std::string fill(w - s.size(), ' ');
  return width < 0 ? s + fill : fill + s;
}

std::string format_g(double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%g", v == 0.0 ? 0.0 : v);
  return n > 0 ? std::string(buf) : std::string();
}

}  // namespace kingpin::host
