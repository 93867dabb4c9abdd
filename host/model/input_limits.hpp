// What a car's numbers may be. The bounds are wide enough for any road or
// race vehicle and narrow enough to catch a unit slip (metres for mm, % for
// a fraction) or a typo before it reaches the maths, where it would come
// out as nonsense rather than an error (a CG 1e-300 mm high once gave
// 5.5e303 % anti-dive; a point 1e300 mm away, "-nan mm" in a message).
#pragma once

namespace kingpin::host {

// Every coordinate of a point as a file gives it (hard points, damper ends,
// the ground's height): within 100 m of the file's origin. (A vehicle's
// frame may put an axle metres from its origin; each corner's points must
// then lie within the engines' range, kingpin::kMaxCoordinateMm of its
// contact patch, checked when its linkage is made. [tables] ranges have
// their own limit, geometry_file.cpp's kMaxTableSpanMm.)
inline constexpr double kMaxFileCoordinateMm = 1e5;

// A length of the car (wheelbase, CG height, loaded wheel radius): no
// wheeled vehicle has one under 10 mm or over 100 m.
inline constexpr double kMinLengthMm = 10.0;
inline constexpr double kMaxLengthMm = 1e5;

// mm of rack per steering-wheel turn, either sign: racks move some 40 to
// 120 mm a turn; under 1 or over 1000 is a ratio in other units.
inline constexpr double kMinRackRatio = 1.0;
inline constexpr double kMaxRackRatio = 1000.0;

inline bool length_in_range(double v) { return v >= kMinLengthMm && v <= kMaxLengthMm; }

}  // namespace kingpin::host
