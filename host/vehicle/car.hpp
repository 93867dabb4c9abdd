// The whole car: its four wheels' corners placed in the body frame, and the
// vehicle data the motions and the anti-geometry need. Read from a vehicle
// file by load_car() (vehicle/car_file.hpp).
//
// Body frame (ISO 8855): x forward, y left, z up; origin on the design
// ground below the vehicle file's origin, whose y = 0 is the car's centre
// plane (the plane the right side mirrors the left about).
//
// Each wheel is solved as a corner (firmware/kinematics) in its own corner
// frame: X outboard, Y up, Z forward, origin on the design ground at its
// design contact patch (rounded to 0.001 mm). A right wheel's frame is the
// mirror image, so every corner is a left-hand corner as `kingpin sweep`
// takes it; the rack is mirrored with it (a right corner's rack is minus
// the car's).
#pragma once

#include <array>
#include <string>

#include "common/math_double.hpp"
#include "kinematics/linkage.hpp"
#include "model/geometry_file.hpp"
#include "vehicle/vehicle_frame.hpp"

namespace kingpin::host {

enum class Axle : unsigned char { front, rear };
enum class Side : unsigned char { left, right };
// The CAN contract's order: FL, FR, RL, RR.
enum class CornerId : unsigned char { fl, fr, rl, rr };

constexpr CornerId corner_of(Axle a, Side s) {
  return static_cast<CornerId>(2 * static_cast<int>(a) + static_cast<int>(s));
}

// "front left", ...; "fl", ...
const char* corner_name(CornerId c);
const char* corner_prefix(CornerId c);

struct CornerModel {
  CornerDesign design;      // this wheel's corner (corner frame)
  Linkage<double> linkage;  // and its solver model
  SourceMap source;         // where the vehicle file gives it: for messages only
  double side = 1.0;        // +1 left, -1 right
  double lateral = 0.0;     // body y of the corner origin, times side (> 0)
  double forward = 0.0;     // body x of the corner origin
  double ground_offset = 0.0;  // design CP height above the ground (within 1 mm): counted as on it
  bool mirrored = false;    // a right wheel made from the left's tables

  // Corner-frame points and directions in the body frame, and back.
  Vec3<double> to_body(const Vec3<double>& corner_point) const;
  Vec3<double> to_body_direction(const Vec3<double>& corner_direction) const;
  Vec3<double> to_corner_direction(const Vec3<double>& body_direction) const;
};

struct AxleModel {
  bool present = false;
  std::array<CornerModel, 2> side;  // left, right
  double track = 0.0;  // design, contact patch to contact patch, mm
  double x = 0.0;      // body x of the axle: the mean of its wheel centres'
  bool steered = false;  // [front.rack]
};

enum class Mount : unsigned char { outboard, inboard };

struct VehicleData {
  double wheelbase = 0.0;       // mm, front to rear wheel centres
  double cg_height = 0.0;       // mm above the ground
  double cg_from_front = 0.0;   // mm behind the front axle
  double front_brake_share = 0.0;  // of the braking force, 0..1
  double front_drive_share = 0.0;  // of the drive force, 0..1
  std::array<Mount, 2> brakes = {Mount::outboard, Mount::outboard};  // front, rear
  std::array<Mount, 2> drive = {Mount::inboard, Mount::inboard};     // front, rear
  bool has_rack_ratio = false;
  double rack_ratio = 0.0;      // mm of rack per steering-wheel turn (counter-clockwise: +rack)
};

struct Car {
  std::string path;
  VehicleFrame frame;
  VehicleData data;
  std::array<AxleModel, 2> axles;  // front, rear (the rear may be absent)

  const AxleModel& axle(Axle a) const { return axles[static_cast<size_t>(a)]; }
  bool has(CornerId c) const { return axles[static_cast<size_t>(c) / 2].present; }
  const CornerModel& corner(CornerId c) const {
    return axles[static_cast<size_t>(c) / 2].side[static_cast<size_t>(c) % 2];
  }

  // What the real-time module needs to relate four corners: the design
  // track of an axle and the wheelbase (mm), and each wheel's design
  // contact patch in the body frame (on the ground: z = 0).
  double track(Axle a) const { return axle(a).track; }
  double wheelbase() const { return data.wheelbase; }
  Vec3<double> contact_patch(CornerId c) const;
  // Body x of the centre of gravity.
  double cg_x() const { return axle(Axle::front).x - data.cg_from_front; }
};

}  // namespace kingpin::host
