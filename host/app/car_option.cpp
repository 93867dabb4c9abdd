#include "app/car_option.hpp"

#include "common/input_error.hpp"
#include "vehicle/car_file.hpp"
#include "vehicle/car_select.hpp"
#include "vehicle/module_vehicle.hpp"

namespace kingpin::host {

ModuleTables module_tables_from(const std::string& car, const CornerFiles& files) {
  if (car.empty()) return build_module_tables(files);
  for (const std::string* f : {&files.front, &files.rear, &files.front_right, &files.rear_right})
    if (!f->empty())
      throw InputError("--car " + car + " and the corner file " + *f + ": give one or the other");
  return car_module_tables(load_car(car));
}

std::string CarWheel::source() const { return car.path + " " + corner_name(id); }

CarWheel load_car_wheel(const std::string& path, const std::vector<std::string>& wheel) {
  const CornerId id = parse_corner(wheel);
  CarWheel w{load_car(path), id};
  if (!w.car.has(id)) throw InputError(path + ": [rear]: missing table: the car has no rear axle");
  return w;
}

}  // namespace kingpin::host
