// Ackermann % of a steered axle: how far the inner wheel's steer angle goes
// toward the ideal for the outer one's. Ideal (100 %): both wheels square
// to lines from one turn centre on the rear axle's line, so for outer angle
// d_o the inner one is d_i,A with cot d_i,A = cot d_o - track / wheelbase.
//   Ackermann % = 100 (d_i - d_o) / (d_i,A - d_o)
// 0 %: parallel steer; above 100 %: more than ideal; negative:
// anti-Ackermann. Undefined (empty) while the axle hardly steers: the
// wheels' mean road-wheel angle below kMinAckermannSteerDeg.
#pragma once

#include <optional>

namespace kingpin::host {

constexpr double kMinAckermannSteerDeg = 0.1;

// Road-wheel steer angles in degrees, left turn positive for both wheels;
// the design wheelbase and track in mm. Templated on the car's number type:
// defined in ackermann_impl.hpp, instantiated for double in the .cpp.
template <typename T>
std::optional<T> ackermann_pct(const T& left_deg, const T& right_deg, const T& wheelbase,
                               const T& track);

}  // namespace kingpin::host
