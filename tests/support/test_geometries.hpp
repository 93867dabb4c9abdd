// Corner geometries the kinematics tests run on, built in code, and the
// one-line "solve from design" the tests share.
#pragma once

#include "common/math_double.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/corner_geometry.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/solver.hpp"

namespace geometries {

// Design spin axis for static camber c and toe t (degrees):
// s0 = (cos c cos t, -sin c, cos c sin t).
kingpin::Vec3<double> spin_axis(double camber_deg, double toe_deg);

// The wheel centre that puts the design contact point at the origin:
// WC = -R d, d the steepest-down unit vector of the wheel plane.
kingpin::Vec3<double> wheel_centre_over_origin(const kingpin::Vec3<double>& spin, double radius);

// (a) The FS front corner: camber -1 deg, toe 0, track 1200, damper on the
// lower arm.
kingpin::CornerGeometry<double> fs_front();

// (b) A rear-like corner: camber -1.5 deg, toe +0.3 deg, toe link behind the
// axle, skewed rack axis, damper on the upper arm.
kingpin::CornerGeometry<double> rear_like();

// (c) Equal, parallel arms in front view (pivot axes along Z), vertical
// upright, tie rod parallel and equal to the arms: the upright translates.
kingpin::CornerGeometry<double> parallelogram();

// A parallelogram whose arms hang vertically at design: the wheel cannot
// rise or fall to first order, so the design Jacobian is singular.
kingpin::CornerGeometry<double> locked();

// The solver's answer at one target, marched from design at Target{0, 0}.
struct Solved {
  kingpin::SolveReport<double> report;
  kingpin::Pose<double> pose;
  kingpin::Characteristics<double> c;
};
Solved solve_from_design(const kingpin::Linkage<double>& k, double travel, double rack);

double distance(const kingpin::Vec3<double>& a, const kingpin::Vec3<double>& b);

}  // namespace geometries
