// Errors in what the user gave us (files, options): the CLI prints the
// message on one line and exits with status 2.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace kingpin::host {

class InputError : public std::runtime_error {
 public:
  // Input echoed in the message may hold any byte: control characters (a
  // NUL, which would cut what() short, or a line break) are written as
  // \xNN so the message stays whole and on one line.
  explicit InputError(const std::string& message) : std::runtime_error(printable(message)) {}
  explicit InputError(const char* message) : InputError(std::string(message)) {}

 private:
  static std::string printable(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7F) {
        out += c;
      } else {
        static const char kHex[] = "0123456789ABCDEF";
        out += "\\x";
        out += kHex[u >> 4];
        out += kHex[u & 0x0F];
      }
    }
    return out;
  }
};

}  // namespace kingpin::host
