#include "app/corner_file_options.hpp"

namespace kingpin::host {

void add_corner_file_options(CLI::App& cmd, CornerFiles& files) {
  cmd.add_option("--front", files.front, "front-left corner geometry (TOML, left-hand)");
  cmd.add_option("--rear", files.rear, "rear-left corner geometry (left-hand)");
  cmd.add_option("--fr", files.front_right,
                 "front-right geometry in the left-hand convention (default: mirror the front)");
  cmd.add_option("--rr", files.rear_right,
                 "rear-right geometry in the left-hand convention (default: mirror the rear)");
}

}  // namespace kingpin::host
