#include "support/axle_oracle.hpp"

#include <cmath>
#include <initializer_list>

namespace axle_oracle {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct V {
  double x, y, z;
};

V of(const Point& p) { return {p.x, p.y, p.z}; }
Point out(const V& v) { return {v.x, v.y, v.z}; }
V add(const V& a, const V& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V sub(const V& a, const V& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V mul(double k, const V& a) { return {k * a.x, k * a.y, k * a.z}; }
double dotp(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V crossp(const V& a, const V& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V unit(const V& a) { return mul(1.0 / std::sqrt(dotp(a, a)), a); }

// Corner frame -> body: x = Z + forward, y = side (X + lateral), z = Y.
V body_point(const Wheel& w, const V& c) {
  return {c.z + w.forward, w.side * (c.x + w.lateral), c.y};
}
V body_dir(const Wheel& w, const V& c) { return {c.z, w.side * c.x, c.y}; }
V corner_dir(const Wheel& w, const V& b) { return {w.side * b.y, b.z, b.x}; }

}  // namespace

Point ground_normal(double roll_deg, double pitch_deg) {
  // The body's axes in the ground frame are R = Ry(pitch) Rx(roll) (roll
  // about x first, right side down +; then pitch about y, nose down +); the
  // ground's up, in the body, is R^T e_z.
  const double r = roll_deg * kPi / 180.0, p = pitch_deg * kPi / 180.0;
  // Rx(roll)^T Ry(pitch)^T e_z, multiplied out step by step.
  const V after_pitch = {-std::sin(p), 0.0, std::cos(p)};  // Ry^T e_z
  const V n = {after_pitch.x, std::cos(r) * after_pitch.y + std::sin(r) * after_pitch.z,
               -std::sin(r) * after_pitch.y + std::cos(r) * after_pitch.z};
  return out(n);
}

bool wheel_on_ground(const Wheel& w, const Point& n_body, double travel, double rack, OnGround& o) {
  const oracle::ExactOracle corner(w.geometry);
  const oracle::Solution s = corner.solve(travel, rack);
  if (!s.solved) return false;
  const V n = corner_dir(w, of(n_body));  // the normal in the corner frame
  const V wc = of(s.pose.wheel_centre);
  const V spin = of(s.pose.spin_axis);
  // The lowest point of the wheel (a disc of the loaded radius) along n.
  const V down = unit(sub(mul(dotp(n, spin), spin), n));
  const V cp = add(wc, mul(w.geometry.wheel_radius, down));
  // The ground: the plane of normal n through cp. The steering axis meets it at g.
  const V lbj = of(s.pose.lbj);
  const V k = sub(of(s.pose.ubj), lbj);
  const V g = add(lbj, mul(dotp(n, sub(cp, lbj)) / dotp(n, k), k));
  // The ground's forward axis (the body's x laid on it) and its outboard
  // axis, in the body and then the corner frame.
  const V nb = of(n_body);
  const V fb = unit(sub(V{1.0, 0.0, 0.0}, mul(nb.x, nb)));
  const V left_b = crossp(nb, fb);
  const V f = corner_dir(w, fb);
  const V outboard = corner_dir(w, mul(w.side, left_b));
  o.travel = travel;
  o.contact_patch = out(cp);
  const V cp_body = body_point(w, cp);
  o.height = dotp(nb, cp_body) - nb.z * w.ground_offset;
  o.scrub = dotp(sub(cp, g), outboard);
  o.trail = dotp(sub(g, cp), f);
  // The wheel in the ground: its outboard direction (the spin axis laid on
  // the ground) and its heading, forward, square to it.
  const V spin_b = body_dir(w, spin);
  const V wheel_out_b = unit(sub(spin_b, mul(dotp(spin_b, nb), nb)));
  const V heading_b = mul(w.side, crossp(wheel_out_b, nb));
  o.scrub_heading = dotp(sub(body_point(w, cp), body_point(w, g)), wheel_out_b);
  o.trail_heading = dotp(sub(body_point(w, g), body_point(w, cp)), heading_b);
  o.camber_ground_deg = -std::asin(dotp(spin, n)) * 180.0 / kPi;
  return true;
}

Axle solve(const Wheel& left, const Wheel& right, const Point& n, double mean, double rack_left,
           double rack_right) {
  Axle a{};
  a.solved = false;
  // F(d) = height_left - height_right at travels mean + d, mean - d.
  auto f = [&](double d, bool& ok) {
    ok = wheel_on_ground(left, n, mean + d, rack_left, a.side[0]) &&
         wheel_on_ground(right, n, mean - d, rack_right, a.side[1]);
    return ok ? a.side[0].height - a.side[1].height : 0.0;
  };
  bool ok = false;
  const double f0 = f(0.0, ok);
  if (!ok) return a;
  // Step out both ways for a sign change, then bisect it to the last bit.
  double lo = 0.0, hi = 0.0, flo = f0;
  bool found = f0 == 0.0;
  for (int i = 1; i <= 100 && !found; ++i) {
    for (double dir : {1.0, -1.0}) {
      const double d = dir * 5.0 * i;
      const double fd = f(d, ok);
      if (ok && (fd <= 0.0) != (f0 <= 0.0)) {
        lo = dir * 5.0 * (i - 1);
        hi = d;
        flo = f(lo, ok);
        found = true;
        break;
      }
    }
  }
  if (!found) return a;
  for (int i = 0; i < 200 && lo != hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    const double fm = f(mid, ok);
    if (!ok) return a;
    if ((fm <= 0.0) == (flo <= 0.0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  f(lo, ok);
  a.solved = ok;
  return a;
}

}  // namespace axle_oracle
