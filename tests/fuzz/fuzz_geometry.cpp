// The geometry file loader on any bytes: parse_geometry then build_linkage
// either succeed or throw InputError (exit 2 in the CLI). Anything else —
// another exception, a crash, a sanitizer report, a stack overflow — is a
// finding.
#include <stddef.h>
#include <stdint.h>

#include <string>
#include <string_view>

#include "common/input_error.hpp"
#include "model/geometry_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const kingpin::host::LoadedCorner g = kingpin::host::parse_geometry(text, "fuzz.toml");
    (void)kingpin::host::build_linkage(g);
  } catch (const kingpin::host::InputError&) {
  }
  return 0;
}
