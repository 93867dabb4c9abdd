// A vehicle file where a command takes corner files: --car for the
// commands that run the real-time module (bridge, replay) and for tables,
// and the wheel `kingpin corner` writes.
#pragma once

#include <string>
#include <vector>

#include "model/module_setup.hpp"
#include "vehicle/car.hpp"

namespace kingpin::host {

// `car` empty: from `files`; else from the vehicle file (with its geometry
// for camber to the road when it has both axles), and `files` must be
// empty (InputError naming both otherwise).
ModuleTables module_tables_from(const std::string& car, const CornerFiles& files);

// One wheel of a vehicle file, named as on the command line ("front
// right", "rl"; car_select.hpp). InputError for a wheel the car does not
// have.
struct CarWheel {
  Car car;
  CornerId id;
  const CornerModel& model() const { return car.corner(id); }
  // "examples/fs_car.toml front right"
  std::string source() const;
};

CarWheel load_car_wheel(const std::string& path, const std::vector<std::string>& wheel);

}  // namespace kingpin::host
