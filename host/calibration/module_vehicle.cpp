#include "calibration/module_vehicle.hpp"

#include <memory>

#include "calibration/car_tables.hpp"
#include "common/fixed_convert.hpp"
#include "common/input_error.hpp"
#include "module/configure.hpp"

namespace kingpin::host {

std::optional<module::VehicleGeometry> module_vehicle(const Car& car) {
  if (!car.axle(Axle::rear).present) return std::nullopt;
  module::VehicleGeometry v = {};
  for (int i = 0; i < 4; ++i) {
    const CornerModel& m = car.corner(static_cast<CornerId>(i));
    v.corner[i] = {to_fixed(m.forward), to_fixed(m.lateral), to_fixed(m.ground_offset)};
  }
  v.axle_spacing = to_fixed(car.axle(Axle::front).x - car.axle(Axle::rear).x);
  return v;
}

void attach_vehicle(ModuleTables& tables, const Car& car) {
  const std::optional<module::VehicleGeometry> v = module_vehicle(car);
  if (!v) return;
  if (!module::usable(*v))
    throw InputError(
        car.path +
        ": the front axle must be ahead of the rear and every wheel off the centre line "
        "for camber to the road");
  tables.vehicle = std::make_shared<const module::VehicleGeometry>(*v);
  tables.geometry_id = module::vehicle_id(*v, tables.geometry_id);
}

ModuleTables car_module_tables(const Car& car) {
  ModuleTables t = build_module_tables(module_geometries(car));
  attach_vehicle(t, car);
  return t;
}

}  // namespace kingpin::host
