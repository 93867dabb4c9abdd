// A point or direction carried by a rigid body, written in coordinates of
// that body's own vectors. With u, v two body vectors, the basis is
//   u' = su u,  v' = sv v,  w' = sw (u' x v')
// with constant scales fixed at design. Under any proper rigid motion
// (u, v) -> (Ru, Rv) we get w' -> Rw', so the same coefficients rebuild the
// moved point with products and sums only: no square roots, no
// trigonometry, which keeps the solver polynomial for the fixed-point core.
//
// The scales exist for fixed point, where every product rounds to a fixed
// quantum: a coefficient times a basis vector should be (unit-sized) x
// (result-sized), so the rounding stays one quantum of the result.
//   BodyScale::unit    su = 1/|u|, sv = 1/|v|, sw = 1: unit basis, for
//                      directions (coefficients unitless, order one)
//   BodyScale::length  su = sv = 1, sw = 1/sqrt(|u||v|): millimetre basis,
//                      for points (coefficients unitless, order one)
#pragma once

#include "kinematics/number_traits.hpp"
#include "kinematics/vec3.hpp"

namespace kingpin {

enum class BodyScale : unsigned char { unit, length };

template <typename T>
struct BodyCoefficients {
  T scale_u;
  T scale_v;
  T scale_w;
  T along_u;
  T along_v;
  T along_w;
};

namespace detail {

template <typename T>
struct BodyBasis {
  Vec3<T> u;
  Vec3<T> v;
  Vec3<T> w;
};

template <typename T>
constexpr BodyBasis<T> body_basis(const BodyCoefficients<T>& c, const Vec3<T>& u,
                                  const Vec3<T>& v) {
  const Vec3<T> bu = c.scale_u * u;
  const Vec3<T> bv = c.scale_v * v;
  return {bu, bv, c.scale_w * cross(bu, bv)};
}

}  // namespace detail

// Coefficients of `offset` in the basis above. Returns false when u and v
// are (nearly) parallel: sin^2 of their angle <= min_sin2.
template <typename T>
inline bool body_coefficients(const Vec3<T>& u, const Vec3<T>& v, const Vec3<T>& offset,
                              const T& min_sin2, BodyCoefficients<T>& out,
                              BodyScale scale = BodyScale::unit) {
  const T one = Math<T>::from_int(1);
  const T length_u = Math<T>::sqrt(norm2(u));
  const T length_v = Math<T>::sqrt(norm2(v));
  const Vec3<T> n = cross((one / length_u) * u, (one / length_v) * v);  // |n| = sin(u, v)
  if (!(norm2(n) > min_sin2)) return false;
  if (scale == BodyScale::unit) {
    out.scale_u = one / length_u;
    out.scale_v = one / length_v;
    out.scale_w = one;
  } else {
    out.scale_u = one;
    out.scale_v = one;
    out.scale_w = one / Math<T>::sqrt(length_u * length_v);
  }
  // Cramer's rule in the basis exactly as body_point() rebuilds it, each
  // coefficient as (offset . x) / (b . x) with x perpendicular to the other
  // two basis vectors, x the cross product of their unit vectors: every
  // product is then the size of `offset`. (The determinant of the scaled
  // basis is a product of three lengths, beyond Q39.24 for a large linkage.)
  const detail::BodyBasis<T> b = detail::body_basis(out, u, v);
  const Vec3<T> hu = (one / Math<T>::sqrt(norm2(b.u))) * b.u;
  const Vec3<T> hv = (one / Math<T>::sqrt(norm2(b.v))) * b.v;
  const Vec3<T> hw = (one / Math<T>::sqrt(norm2(b.w))) * b.w;
  const Vec3<T> xu = cross(hv, hw);
  const Vec3<T> xv = cross(hw, hu);
  const Vec3<T> xw = cross(hu, hv);
  const T du = dot(b.u, xu), dv = dot(b.v, xv), dw = dot(b.w, xw);
  out.along_u = dot(offset, xu) / du;
  out.along_v = dot(offset, xv) / dv;
  out.along_w = dot(offset, xw) / dw;
  // x is perpendicular to the other two only to its rounding: one round of
  // refinement on what the coefficients miss brings the rebuilt point back
  // to the rounding of its own products.
  const Vec3<T> miss = offset - (out.along_u * b.u + out.along_v * b.v + out.along_w * b.w);
  out.along_u = out.along_u + dot(miss, xu) / du;
  out.along_v = out.along_v + dot(miss, xv) / dv;
  out.along_w = out.along_w + dot(miss, xw) / dw;
  return true;
}

template <typename T>
constexpr Vec3<T> body_point(const BodyCoefficients<T>& c, const Vec3<T>& u, const Vec3<T>& v) {
  const detail::BodyBasis<T> b = detail::body_basis(c, u, v);
  return c.along_u * b.u + c.along_v * b.v + c.along_w * b.w;
}

// body_point(c, u, v).y alone, from the same products (the same value, for
// a third of the work): the wheel-centre height residual needs no more.
template <typename T>
constexpr T body_point_height(const BodyCoefficients<T>& c, const Vec3<T>& u, const Vec3<T>& v) {
  const T bu_x = c.scale_u * u.x, bu_y = c.scale_u * u.y, bu_z = c.scale_u * u.z;
  const T bv_x = c.scale_v * v.x, bv_y = c.scale_v * v.y, bv_z = c.scale_v * v.z;
  const T bw_y = c.scale_w * (bu_z * bv_x - bu_x * bv_z);
  return c.along_u * bu_y + c.along_v * bv_y + c.along_w * bw_y;
}

// The change of body_point() for a change du of u and dv of v (its
// derivative, exact since body_point is bilinear in u and v at first order).
template <typename T>
constexpr Vec3<T> body_point_change(const BodyCoefficients<T>& c, const Vec3<T>& u,
                                    const Vec3<T>& v, const Vec3<T>& du, const Vec3<T>& dv) {
  const Vec3<T> bu = c.scale_u * u;
  const Vec3<T> bv = c.scale_v * v;
  const Vec3<T> dbu = c.scale_u * du;
  const Vec3<T> dbv = c.scale_v * dv;
  return c.along_u * dbu + c.along_v * dbv +
         (c.along_w * c.scale_w) * (cross(dbu, bv) + cross(bu, dbv));
}

// The gradient of body_point(c, u, v).y with respect to u (into d_u) and to
// v (into d_v): the same values body_point_change() gives for each unit
// change of u and of v, from the few products that are not zero. With
// bu = su u, bv = sv v the point is au bu + av bv + aw sw (bu x bv), and
// (bu x bv).y = bu.z bv.x - bu.x bv.z.
template <typename T>
constexpr void body_point_height_gradient(const BodyCoefficients<T>& c, const Vec3<T>& u,
                                          const Vec3<T>& v, Vec3<T>& d_u, Vec3<T>& d_v) {
  const T zero = Math<T>::from_int(0);
  const T w = c.along_w * c.scale_w;
  const T bu_x = c.scale_u * u.x, bu_z = c.scale_u * u.z;
  const T bv_x = c.scale_v * v.x, bv_z = c.scale_v * v.z;
  d_u = {w * (zero - c.scale_u * bv_z), c.along_u * c.scale_u, w * (c.scale_u * bv_x)};
  d_v = {w * (bu_z * c.scale_v), c.along_v * c.scale_v, w * (zero - bu_x * c.scale_v)};
}

}  // namespace kingpin
