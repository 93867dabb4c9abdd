// A solved pose's derivative part settled onto the implicit-function
// theorem. Newton's iterates in duals carry a derivative one step behind
// their value, and a solve that takes no step none of its own
// (common/dual.hpp): with the value converged, r(x; p) = 0 to tolerance,
// the derivative the theorem gives is x' = -J^-1 dr/dp. One
// Newton step on the derivative alone gets it, whatever it was before: the
// dual residual's derivative part is J x' + dr/dp, and
//   x' - J^-1 (J x' + dr/dp) = -J^-1 dr/dp
// (linear in x', so one step is exact to rounding). The value is left as
// it is, so a dual solve's values stay the double solve's to the bit.
#pragma once

#include <limits>

#include "common/dual.hpp"
#include "kinematics/linkage.hpp"

namespace kingpin::host {

// Callers settle only where common/dual.hpp's kHasDerivative<T> holds:
// double has nothing to settle, and its solve stays as it was.

// `p` solved for `t`: its derivative part becomes -J^-1 dr/dp. NaN where
// J is singular at p (a limit of the linkage's travel: no derivative).
void settle_derivative(const Linkage<Dual>& k, Pose<Dual>& p, const Target<Dual>& t);

// The same for a scalar root x of f(x; p) = 0 solved on the value, with
// f's value `f` there and its slope df/dx `slope`: x' becomes
// x' - f' / slope (f' the derivative part of f, slope's value). NaN for a
// slope of 0.
inline void settle_root(Dual& x, const Dual& f, const Dual& slope) {
  x.d = slope.v != 0.0 ? x.d - f.d / slope.v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace kingpin::host
