// The vehicle file loader on any bytes: parse_car() (the [frame], both
// axles' corners placed on the body and their linkages, the [vehicle]
// data) either succeeds or throws InputError (exit 2 in the CLI). Anything
// else — another exception, a crash, a sanitizer report, a stack overflow —
// is a finding. A car it returns must keep what car.hpp, vehicle_frame.hpp
// and docs/conventions.md ("Vehicle file") promise; a failed check aborts:
//   - [frame] a signed permutation of x, y, z, its ground within +-100 m;
//   - a front axle; a rear one only behind it, with the wheelbase its wheel
//     centres give (within 1 mm); no rear rack;
//   - the wheelbase and cg_height within 10..100000 mm, the CG between the
//     axles, the shares within 0..1, a rack ratio only with a rack and
//     within 1..1000 mm per turn either sign;
//   - each axle's track positive and finite, both corners given it; each
//     corner on its side (lateral > 0, side +1 left, -1 right), its origin
//     at its design contact patch (to the 0.001 mm rounding), the patch
//     within 1 mm of the ground and of the other side's, its radius within
//     10..100000 mm; Car::contact_patch on the ground, left wheels left.
#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/input_error.hpp"
#include "kinematics/contact_point.hpp"
#include "model/input_limits.hpp"
#include "vehicle/car_file.hpp"

namespace {

using kingpin::host::Axle;
using kingpin::host::AxleModel;
using kingpin::host::Car;
using kingpin::host::CornerId;
using kingpin::host::CornerModel;
using kingpin::host::Mount;
using kingpin::host::Side;

// A failed check names its line (clang's __builtin_LINE: the caller's).
void require(bool ok, int line = __builtin_LINE()) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_vehicle.cpp:%d: check failed\n", line);
  std::abort();
}

bool finite(const kingpin::Vec3<double>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool mount_ok(Mount m) { return m == Mount::inboard || m == Mount::outboard; }

void check_frame(const kingpin::host::VehicleFrame& f) {
  bool used[3] = {false, false, false};
  for (int r = 0; r < 3; ++r) {
    require(f.axis[r] >= 0 && f.axis[r] <= 2 && !used[f.axis[r]]);
    used[f.axis[r]] = true;
    require(f.sign[r] == 1.0 || f.sign[r] == -1.0);
  }
  require(std::fabs(f.ground) <= kingpin::host::kMaxFileCoordinateMm);
}

void check_axle(const Car& car, Axle axle) {
  const AxleModel& a = car.axle(axle);
  require(std::isfinite(a.track) && a.track > 0.0);
  require(std::isfinite(a.x));
  require(axle == Axle::front || !a.steered);
  for (Side s : {Side::left, Side::right}) {
    const CornerId id = kingpin::host::corner_of(axle, s);
    const CornerModel& m = car.corner(id);
    const auto& g = m.design.geometry;
    require(m.side == (s == Side::left ? 1.0 : -1.0));
    require(s == Side::right || !m.mirrored);
    require(std::isfinite(m.lateral) && m.lateral > 0.0 && std::isfinite(m.forward));
    require(std::fabs(m.ground_offset) <= 1.0);
    require(m.design.steered == a.steered);
    require(g.has_track && g.track == a.track);
    require(kingpin::host::length_in_range(g.wheel_radius));
    // The corner frame's origin is the design contact patch, rounded.
    const kingpin::Vec3<double> cp = kingpin::contact_point(
        g.points.at(kingpin::PointId::wheel_centre), g.spin_axis, g.wheel_radius);
    require(finite(cp));
    require(std::fabs(cp.x) <= 0.0005 + 1e-6 && std::fabs(cp.z) <= 0.0005 + 1e-6);
    require(std::fabs(cp.y - m.ground_offset) <= 1e-6);
    const kingpin::Vec3<double> body = car.contact_patch(id);
    require(finite(body) && body.z == 0.0);
    require(s == Side::left ? body.y > 0.0 : body.y < 0.0);
  }
  require(std::fabs(a.side[0].ground_offset - a.side[1].ground_offset) <= 1.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Car car;
  try {
    car = kingpin::host::parse_car(text, "fuzz.toml");
  } catch (const kingpin::host::InputError&) {
    return 0;
  }
  require(car.path == "fuzz.toml");
  check_frame(car.frame);
  require(car.axle(Axle::front).present);
  check_axle(car, Axle::front);
  const kingpin::host::VehicleData& d = car.data;
  if (car.axle(Axle::rear).present) {
    check_axle(car, Axle::rear);
    const double from_centres = car.axle(Axle::front).x - car.axle(Axle::rear).x;
    require(from_centres > 0.0);
    require(std::fabs(d.wheelbase - from_centres) <= 1.0);
  }
  require(kingpin::host::length_in_range(d.wheelbase));
  require(kingpin::host::length_in_range(d.cg_height));
  require(d.cg_from_front > 0.0 && d.cg_from_front < d.wheelbase);
  require(std::isfinite(car.cg_x()));
  require(d.front_brake_share >= 0.0 && d.front_brake_share <= 1.0);
  require(d.front_drive_share >= 0.0 && d.front_drive_share <= 1.0);
  for (size_t i = 0; i < 2; ++i) require(mount_ok(d.brakes[i]) && mount_ok(d.drive[i]));
  if (d.has_rack_ratio) {
    require(std::fabs(d.rack_ratio) >= kingpin::host::kMinRackRatio &&
            std::fabs(d.rack_ratio) <= kingpin::host::kMaxRackRatio);
    require(car.axle(Axle::front).steered);
  } else {
    require(d.rack_ratio == 0.0);
  }
  return 0;
}
