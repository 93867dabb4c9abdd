#include "vehicle/module_vehicle.hpp"

#include "common/fixed_convert.hpp"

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

}  // namespace kingpin::host
