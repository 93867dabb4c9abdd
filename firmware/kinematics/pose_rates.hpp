// How a solved pose moves with travel and with rack: the implicit-function
// theorem on the constraints r(x; travel, rack) = 0 (linkage.hpp) gives
//   J dx/dtravel = e8 (r8, the height residual, falls 1 mm per mm of travel)
//   J dx/drack   = sum over the residuals i whose fixed end is on the rack
//                  (the tie rod's, r7) of ei d_i . a / L_i: each falls as
//                  that end moves along a (d_i from it to the solved point)
// with J the constraint Jacobian at the pose: exact rates, one
// factorisation, no finite difference.
#pragma once

#include "kinematics/linear_solve.hpp"
#include "kinematics/linkage.hpp"
#include "kinematics/number_traits.hpp"

namespace kingpin {

namespace detail {

template <typename T>
constexpr Pose<T> pose_of(const T (&x)[kUnknowns]) {
  return {{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}};
}

}  // namespace detail

// d pose / d travel into `per_travel` and, when `per_rack` is given,
// d pose / d rack into it (each joint's velocity, mm per mm). False when
// the Jacobian is singular at `p` (a limit of the linkage's travel).
template <typename T>
constexpr bool pose_rates(const Linkage<T>& k, const Pose<T>& p, const T& rack, Pose<T>& per_travel,
                          Pose<T>* per_rack = nullptr) {
  LuFactors<T, kUnknowns> f = {};
  jacobian(k, p, rack, f.lu);
  if (!lu_factor(f)) return false;
  T rhs[kUnknowns] = {};
  T x[kUnknowns] = {};
  rhs[kHeightResidual] = Math<T>::from_int(1);
  lu_solve(f, rhs, x);
  per_travel = detail::pose_of(x);
  if (per_rack != nullptr) {
    T b[kUnknowns] = {};
    for (int i = 0; i < kDistanceResiduals; ++i)  // the residuals whose fixed end the rack moves
      if (detail::joins(i).on_rack)
        b[i] = dot(detail::residual_vector(k, p, i, rack), k.geometry.rack_axis) * k.inv_length[i];
    lu_solve(f, b, x);
    *per_rack = detail::pose_of(x);
  }
  return true;
}

}  // namespace kingpin
