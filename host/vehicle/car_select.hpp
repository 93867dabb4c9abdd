// Naming a wheel on the command line: "front" / "rear" with an optional
// "left" / "right" (default left), or one word "fl", "fr", "rl", "rr".
#pragma once

#include <string>
#include <vector>

#include "vehicle/car.hpp"

namespace kingpin::host {

// The words may come as one argument ("front right", as the help writes
// it) or several. InputError for anything else.
CornerId parse_corner(const std::vector<std::string>& words);

}  // namespace kingpin::host
