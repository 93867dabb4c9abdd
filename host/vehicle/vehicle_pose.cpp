#include "vehicle/vehicle_pose.hpp"

#include <cmath>

#include "common/degrees.hpp"
#include "common/format_fixed.hpp"
#include "kinematics/solver.hpp"
#include "vehicle/ackermann.hpp"
#include "vehicle/anti_geometry.hpp"
#include "vehicle/axle_roll_centre.hpp"
#include "vehicle/ground_frame.hpp"
#include "vehicle/wheel_on_ground.hpp"

namespace kingpin::host {
namespace {

CornerValues corner_values(const CornerModel& m, const CornerState& s, const GroundFrame& ground) {
  CornerValues v;
  v.target = s.at;
  const CornerGround g = corner_ground(m, ground);
  v.c = ground_characteristics(m.linkage, s.pose, s.at, g);
  v.iterations = s.iterations;
  v.camber_ground_deg = -Math<double>::asin_deg(dot(spin_axis_of(m.linkage, s.pose), g.normal));
  return v;
}

AxleValues axle_values(const Car& car, Axle which, const CornerValues& l, const CornerValues& r,
                       const GroundFrame& ground) {
  const AxleModel& a = car.axle(which);
  const VehicleData& d = car.data;
  AxleValues v;
  const double height = 0.5 * (ground_height(a.side[0], l.c.contact_point, ground.normal) +
                               ground_height(a.side[1], r.c.contact_point, ground.normal));
  const AxleRollCentre rc = axle_roll_centre(a, l.c, r.c, ground, height);
  v.rc_height_mm = rc.height;
  v.rc_lateral_mm = rc.lateral;
  const Vec3<double> across = a.side[0].to_body(l.c.contact_point) - a.side[1].to_body(r.c.contact_point);
  v.track_mm = dot(ground.left, across);
  if (which == Axle::front && a.steered)
    v.ackermann_pct = ackermann_pct(l.c.steer_deg, -r.c.steer_deg, d.wheelbase, a.track);
  const size_t i = static_cast<size_t>(which);
  const double brake = which == Axle::front ? d.front_brake_share : 1.0 - d.front_brake_share;
  const double drive = which == Axle::front ? d.front_drive_share : 1.0 - d.front_drive_share;
  v.anti_brake_pct = axle_anti_pct(a, l.c, r.c, which, d.brakes[i], brake, d, ground);
  v.anti_drive_pct = axle_anti_pct(a, l.c, r.c, which, d.drive[i], drive, d, ground);
  return v;
}

}  // namespace

std::string describe(const VehicleInputs& in) {
  return "heave " + format_fixed(in.heave_mm, 2) + " mm, roll " + format_fixed(in.roll_deg, 2) + " deg, pitch " +
         format_fixed(in.pitch_deg, 2) + " deg, rack " + format_fixed(in.rack_mm, 2) + " mm";
}

VehicleState design_state(const Car& car) {
  VehicleState s;
  for (Axle a : {Axle::front, Axle::rear})
    if (car.axle(a).present) s.axle[static_cast<size_t>(a)] = design_state(car.axle(a));
  return s;
}

double axle_mean_travel(const Car& car, Axle a, const VehicleInputs& in) {
  return in.heave_mm + (car.axle(a).x - car.cg_x()) * std::tan(in.pitch_deg * kRadPerDeg);
}

void solve_pose(const Car& car, const VehicleInputs& in, VehicleState& state) {
  const GroundFrame ground = ground_frame(in.roll_deg, in.pitch_deg);
  const std::string text = describe(in);
  for (Axle a : {Axle::front, Axle::rear}) {
    if (!car.axle(a).present) continue;
    const AxleGoal goal = {ground.normal, axle_mean_travel(car, a, in), in.rack_mm};
    solve_axle(car.axle(a), a, goal, state.axle[static_cast<size_t>(a)], text);
  }
}

VehicleRow evaluate(const Car& car, int step, const VehicleInputs& in, const VehicleState& state) {
  const GroundFrame ground = ground_frame(in.roll_deg, in.pitch_deg);
  VehicleRow row;
  row.step = step;
  row.in = in;
  if (car.data.has_rack_ratio) row.steering_wheel_deg = in.rack_mm / car.data.rack_ratio * 360.0;
  for (Axle a : {Axle::front, Axle::rear}) {
    const AxleModel& axle = car.axle(a);
    if (!axle.present) continue;
    const AxleState& s = state.axle[static_cast<size_t>(a)];
    const CornerValues l = corner_values(axle.side[0], s.side[0], ground);
    const CornerValues r = corner_values(axle.side[1], s.side[1], ground);
    row.corner[static_cast<size_t>(corner_of(a, Side::left))] = l;
    row.corner[static_cast<size_t>(corner_of(a, Side::right))] = r;
    row.axle[static_cast<size_t>(a)] = axle_values(car, a, l, r, ground);
  }
  return row;
}

}  // namespace kingpin::host
