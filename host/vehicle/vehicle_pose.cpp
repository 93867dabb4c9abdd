#include "vehicle/vehicle_pose.hpp"

#include "common/format_fixed.hpp"
#include "common/math_double.hpp"
#include "vehicle/vehicle_pose_impl.hpp"

namespace kingpin::host {

std::string describe(const VehicleInputs& in) {
  return "heave " + format_fixed(in.heave_mm, 2) + " mm, roll " + format_fixed(in.roll_deg, 2) +
         " deg, pitch " + format_fixed(in.pitch_deg, 2) + " deg, rack " +
         format_fixed(in.rack_mm, 2) + " mm";
}

template VehicleState design_state(const Car&);
template double axle_mean_travel(const Car&, Axle, const VehicleInputs&);
template void solve_pose(const Car&, const VehicleInputs&, VehicleState&);
template VehicleRow evaluate(const Car&, int, const VehicleInputs&, const VehicleState&);

}  // namespace kingpin::host
