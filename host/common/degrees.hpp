// Radians per degree: every interface is in degrees (docs/conventions.md),
// the maths in radians. One constant for the host (the corner core has its
// own, Math<T>::kDegPerRad, in its number traits).
#pragma once

namespace kingpin::host {

inline constexpr double kRadPerDeg = 0.017453292519943295769236907684886;

}  // namespace kingpin::host
