// The command line on any argument vector: the input's lines are the
// arguments after `kingpin`, parsed by every subcommand's CLI11 options and
// checked as the subcommand checks them before it reads a file
// (CommandMode::check_only: nothing is opened, written or sent). The only
// exceptions are CLI11's (a parse error, or a request for help or the
// version) and InputError (the CLI's exit 2); anything else — another
// exception, a crash, a sanitizer report — is a finding.
#include <stddef.h>
#include <stdint.h>

#include <algorithm>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "common/input_error.hpp"

namespace {

constexpr size_t kMaxArguments = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  size_t start = 0;
  while (start <= text.size() && args.size() < kMaxArguments) {
    const size_t end = std::min(text.find('\n', start), text.size());
    args.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  CLI::App app("kingpin", "kingpin");
  app.set_version_flag("--version", "kingpin fuzz");
  kingpin::host::add_commands(app, kingpin::host::CommandMode::check_only);
  try {
    app.parse(args);
  } catch (const CLI::Error&) {
  } catch (const kingpin::host::InputError&) {
  }
  return 0;
}
