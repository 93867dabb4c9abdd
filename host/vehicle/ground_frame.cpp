#include "vehicle/ground_frame.hpp"

#include <cmath>

#include "common/degrees.hpp"

namespace kingpin::host {

GroundFrame ground_frame(double roll_deg, double pitch_deg) {
  const double sr = std::sin(roll_deg * kRadPerDeg), cr = std::cos(roll_deg * kRadPerDeg);
  const double sp = std::sin(pitch_deg * kRadPerDeg), cp = std::cos(pitch_deg * kRadPerDeg);
  GroundFrame g;
  g.normal = {-sp, sr * cp, cr * cp};
  // e_x less its normal part, normalised; then n x f.
  const Vec3<double> ex = {1.0, 0.0, 0.0};
  const Vec3<double> f = ex - g.normal.x * g.normal;
  g.forward = (1.0 / std::sqrt(norm2(f))) * f;
  g.left = cross(g.normal, g.forward);
  return g;
}

}  // namespace kingpin::host
