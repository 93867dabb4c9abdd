#include "vehicle/car.hpp"

namespace kingpin::host {

const char* corner_name(CornerId c) {
  static const char* const names[] = {"front left", "front right", "rear left", "rear right"};
  return names[static_cast<int>(c)];
}

const char* corner_prefix(CornerId c) {
  static const char* const names[] = {"fl", "fr", "rl", "rr"};
  return names[static_cast<int>(c)];
}

}  // namespace kingpin::host
