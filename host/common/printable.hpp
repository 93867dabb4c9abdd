// Text from a file, fit for a one-line error message: at most `max`
// characters, bytes outside printable ASCII as \xNN (a NUL or a newline
// cannot cut or split the message), "..." when cut. Every reader that
// echoes what a file says (the DBC and log readers, the geometry and
// vehicle files' TOML) passes it through here, so a 10 MB value costs a
// message of a few dozen characters, never 10 MB of standard error.
#pragma once

#include <string>
#include <string_view>

namespace kingpin::host {

inline std::string printable(std::string_view s, size_t max = 40) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (size_t i = 0; i < s.size() && i < max; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0x0F];
    }
  }
  if (s.size() > max) out += "...";
  return out;
}

}  // namespace kingpin::host
