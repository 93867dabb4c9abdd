#include "common/printf_string.hpp"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace kingpin::host {

std::string printf_string(const char* format, ...) {  // NOLINT(cert-dcl50-cpp): see the header
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text;
  int written = -1;
  if (length >= 0) {
    text.resize(static_cast<size_t>(length));
    // C++17: data() is writable, and the terminating NUL slot is there.
    written = std::vsnprintf(text.data(), text.size() + 1, format, again);
  }
  va_end(again);
  if (written != length || length < 0)
    throw std::runtime_error(std::string("printf_string: cannot format \"") + format + "\"");
  return text;
}

}  // namespace kingpin::host
