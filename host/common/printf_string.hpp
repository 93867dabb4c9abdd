// printf-style formatting into a std::string as long as the text needs:
// no fixed buffer to cut a message short, and the one place where
// vsnprintf's result is checked (clang-tidy's cert-err33-c).
#pragma once

#include <string>

namespace kingpin::host {

// The text `format` makes of the arguments. Throws std::runtime_error when
// the C library refuses the format (a bug in the caller, never input).
// C varargs on purpose (cert-dcl50-cpp asks for a parameter pack): the
// format attribute has the compiler check every call's arguments against
// its format, which a pack forwarding to vsnprintf would lose.
std::string printf_string(const char* format, ...)  // NOLINT(cert-dcl50-cpp)
    __attribute__((format(printf, 1, 2)));

}  // namespace kingpin::host
