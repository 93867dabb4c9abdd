#include "calibration/car_option.hpp"

#include "calibration/module_vehicle.hpp"
#include "common/input_error.hpp"
#include "vehicle/car_file.hpp"

namespace kingpin::host {

ModuleTables module_tables_from(const std::string& car, const CornerFiles& files) {
  if (car.empty()) return build_module_tables(files);
  for (const std::string* f : {&files.front, &files.rear, &files.front_right, &files.rear_right})
    if (!f->empty())
      throw InputError("--car " + car + " and the corner file " + *f + ": give one or the other");
  return car_module_tables(load_car(car));
}

}  // namespace kingpin::host
