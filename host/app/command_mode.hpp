// What a subcommand's callback does once CLI11 has parsed its options.
#pragma once

namespace kingpin::host {

enum class CommandMode {
  run,         // check the options, then read, compute and write
  check_only,  // check the options as `run` does first, then stop: no file is
               // opened, nothing is sent (the command-line fuzz target)
};

}  // namespace kingpin::host
