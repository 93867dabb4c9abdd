// The reference solver; see exact_oracle.hpp. Deliberately uses its own
// vector helpers (not kinematics/vec3.hpp's operators).
#include "support/exact_oracle.hpp"

#include <cmath>

namespace oracle {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

struct V {
  double x, y, z;
};

V of(const Point& p) { return {p.x, p.y, p.z}; }
Point to_point(const V& v) { return {v.x, v.y, v.z}; }
V add(const V& a, const V& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V sub(const V& a, const V& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V scale(double s, const V& a) { return {s * a.x, s * a.y, s * a.z}; }
double dotp(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V crossp(const V& a, const V& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double len(const V& a) { return std::sqrt(dotp(a, a)); }
V unit(const V& a) { return scale(1.0 / len(a), a); }
double dist(const V& a, const V& b) { return len(sub(a, b)); }

// Rodrigues: p rotated by theta about the line through `at` along unit `e`.
V rotate(const V& p, const V& at, const V& e, double theta) {
  const V r = sub(p, at);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const V turned = add(add(scale(c, r), scale(s, crossp(e, r))), scale(dotp(e, r) * (1.0 - c), e));
  return add(at, turned);
}

// Circle of a ball joint about its pivot axis.
struct Circle {
  V centre;
  V axis;  // unit, front -> rear
  V e1;    // unit, centre -> design joint
  V e2;    // axis x e1
  double radius;
};

Circle circle_of(const V& front, const V& rear, const V& joint) {
  Circle c{};
  c.axis = unit(sub(rear, front));
  c.centre = add(front, scale(dotp(sub(joint, front), c.axis), c.axis));
  const V r = sub(joint, c.centre);
  c.radius = len(r);
  c.e1 = scale(1.0 / c.radius, r);
  c.e2 = crossp(c.axis, c.e1);
  return c;
}

V on_circle(const Circle& c, double phi) {
  return add(c.centre,
             scale(c.radius, add(scale(std::cos(phi), c.e1), scale(std::sin(phi), c.e2))));
}

// Roots of |on_circle(phi) - q| = L: A cos phi + B sin phi = C.
bool circle_roots(const Circle& c, const V& q, double l, double (&phi)[2]) {
  const V w = sub(c.centre, q);
  const double a = 2.0 * c.radius * dotp(c.e1, w);
  const double b = 2.0 * c.radius * dotp(c.e2, w);
  const double rhs = l * l - dotp(w, w) - c.radius * c.radius;
  const double amp = std::hypot(a, b);
  if (!(amp > 0.0) || std::fabs(rhs) > amp) return false;
  const double base = std::atan2(b, a);
  const double spread = std::acos(rhs / amp);
  phi[0] = base + spread;
  phi[1] = base - spread;
  return true;
}

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// Point at distances r1, r2, r3 from p1, p2, p3 on the side `side` of the
// plane (p1, p2, p3), measured by the triple product (x-p1).((p2-p1)x(p3-p1)).
bool trilaterate(const V& p1, const V& p2, const V& p3, double r1, double r2, double r3,
                 double side, V& out) {
  const double d = dist(p2, p1);
  const V ex = scale(1.0 / d, sub(p2, p1));
  const double i = dotp(ex, sub(p3, p1));
  const V off = sub(sub(p3, p1), scale(i, ex));
  const double j = len(off);
  if (!(j > 0.0)) return false;
  const V ey = scale(1.0 / j, off);
  const V ez = crossp(ex, ey);
  const double x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
  const double y = (r1 * r1 - r3 * r3 + i * i + j * j) / (2.0 * j) - i * x / j;
  const double z2 = r1 * r1 - x * x - y * y;
  if (z2 < 0.0) return false;
  const double z = side * std::sqrt(z2);
  out = add(p1, add(add(scale(x, ex), scale(y, ey)), scale(z, ez)));
  return true;
}

// Orthonormal frame of the upright by Gram-Schmidt on (UBJ-LBJ, TRO-LBJ).
struct Frame {
  V e[3];
};

Frame frame_of(const V& ubj, const V& lbj, const V& tro) {
  Frame f{};
  f.e[0] = unit(sub(ubj, lbj));
  const V v = sub(tro, lbj);
  f.e[1] = unit(sub(v, scale(dotp(v, f.e[0]), f.e[0])));
  f.e[2] = crossp(f.e[0], f.e[1]);
  return f;
}

V from_frame(const Frame& f, const double (&c)[3]) {
  return add(add(scale(c[0], f.e[0]), scale(c[1], f.e[1])), scale(c[2], f.e[2]));
}

V rack_inner(const kingpin::CornerGeometry<double>& g, double rack) {
  return add(of(g.points.at(kingpin::PointId::tie_rod_inner)), scale(rack, of(g.rack_axis)));
}

}  // namespace

ExactOracle::ExactOracle(const kingpin::CornerGeometry<double>& g) : g_(g) {
  const kingpin::Hardpoints<double>& h = g.points;
  const V ubj = of(h.at(kingpin::PointId::upper_ball_joint));
  const V lbj = of(h.at(kingpin::PointId::lower_ball_joint));
  const V tro = of(h.at(kingpin::PointId::tie_rod_outer));
  const V tri = of(h.at(kingpin::PointId::tie_rod_inner));
  upright_len_ = dist(ubj, lbj);
  tro_to_ubj_ = dist(tro, ubj);
  tro_to_lbj_ = dist(tro, lbj);
  tie_rod_len_ = dist(tro, tri);
  // The UBJ root that is the design (phi = 0) at theta = 0.
  ubj_branch_ = 1.0;
  const Circle upper = circle_of(of(h.at(kingpin::PointId::upper_front)),
                                 of(h.at(kingpin::PointId::upper_rear)), ubj);
  double phi[2] = {0.0, 0.0};
  if (circle_roots(upper, lbj, upright_len_, phi))
    ubj_branch_ = std::fabs(wrap(phi[0])) <= std::fabs(wrap(phi[1])) ? 1.0 : -1.0;
  const double triple = dotp(sub(tro, ubj), crossp(sub(lbj, ubj), sub(tri, ubj)));
  tro_side_ = triple >= 0.0 ? 1.0 : -1.0;
  const Frame f = frame_of(ubj, lbj, tro);
  const V wc = sub(of(h.at(kingpin::PointId::wheel_centre)), lbj);
  const V s = of(g.spin_axis);
  for (int i = 0; i < 3; ++i) {
    wc_in_frame_[i] = dotp(wc, f.e[i]);
    spin_in_frame_[i] = dotp(s, f.e[i]);
  }
}

bool ExactOracle::pose_at_angle(double theta_rad, double rack, Pose& out) const {
  const kingpin::Hardpoints<double>& h = g_.points;
  const Circle lower =
      circle_of(of(h.at(kingpin::PointId::lower_front)), of(h.at(kingpin::PointId::lower_rear)),
                of(h.at(kingpin::PointId::lower_ball_joint)));
  const V lbj = on_circle(lower, theta_rad);
  const Circle upper =
      circle_of(of(h.at(kingpin::PointId::upper_front)), of(h.at(kingpin::PointId::upper_rear)),
                of(h.at(kingpin::PointId::upper_ball_joint)));
  double phi[2] = {0.0, 0.0};
  if (!circle_roots(upper, lbj, upright_len_, phi)) return false;
  const double phi_rad = wrap(ubj_branch_ > 0.0 ? phi[0] : phi[1]);
  const V ubj = on_circle(upper, phi_rad);
  V tro{};
  if (!trilaterate(ubj, lbj, rack_inner(g_, rack), tro_to_ubj_, tro_to_lbj_, tie_rod_len_,
                   tro_side_, tro))
    return false;
  const Frame f = frame_of(ubj, lbj, tro);
  const V wc = add(lbj, from_frame(f, wc_in_frame_));
  const V s = from_frame(f, spin_in_frame_);
  // Contact point: one radius along the steepest-down unit vector of the
  // wheel plane, i.e. -Y minus its component along s, normalised.
  const V down = {0.0, -1.0, 0.0};
  const V d = unit(sub(down, scale(dotp(down, s), s)));
  out.theta_rad = theta_rad;
  out.phi_rad = phi_rad;
  out.ubj = to_point(ubj);
  out.lbj = to_point(lbj);
  out.tro = to_point(tro);
  out.wheel_centre = to_point(wc);
  out.spin_axis = to_point(s);
  out.contact_point = to_point(add(wc, scale(g_.wheel_radius, d)));
  return true;
}

Angles ExactOracle::angles_of(const Pose& p) const {
  const V s = of(p.spin_axis);
  const V lbj = of(p.lbj);
  const V k = sub(of(p.ubj), lbj);
  const V cp = of(p.contact_point);
  Angles a{};
  a.camber_deg = -std::asin(s.y) * kDeg;
  a.toe_deg = std::atan2(s.z, s.x) * kDeg;
  a.caster_deg = std::atan2(-k.z, k.y) * kDeg;
  a.kpi_deg = std::atan2(-k.x, k.y) * kDeg;
  a.steer_deg = g_.static_toe_deg - a.toe_deg;
  // Ground point of the steering axis: LBJ + t k at height CP_y.
  const double t = (cp.y - lbj.y) / k.y;
  const V ground = add(lbj, scale(t, k));
  a.scrub_mm = cp.x - ground.x;
  a.trail_mm = ground.z - cp.z;
  return a;
}

Point ExactOracle::on_lower_arm(const Point& design_point, const Pose& p) const {
  const V front = of(g_.points.at(kingpin::PointId::lower_front));
  const V e = unit(sub(of(g_.points.at(kingpin::PointId::lower_rear)), front));
  return to_point(rotate(of(design_point), front, e, p.theta_rad));
}

Point ExactOracle::on_upper_arm(const Point& design_point, const Pose& p) const {
  const V front = of(g_.points.at(kingpin::PointId::upper_front));
  const V e = unit(sub(of(g_.points.at(kingpin::PointId::upper_rear)), front));
  return to_point(rotate(of(design_point), front, e, p.phi_rad));
}

namespace {

// f(theta) = WC_y(theta) - target; ok false where the links do not close.
struct Sample {
  bool ok;
  double theta;
  double f;
};

}  // namespace

Solution ExactOracle::solve(double travel, double rack) const {
  const double target = g_.points.at(kingpin::PointId::wheel_centre).y + travel;
  Solution sol{};
  sol.solved = false;
  auto sample = [&](double theta) {
    Pose p{};
    const bool ok = pose_at_angle(theta, rack, p);
    return Sample{ok, theta, ok ? p.wheel_centre.y - target : 0.0};
  };
  auto finish = [&](double theta) {
    sol.solved = pose_at_angle(theta, rack, sol.pose);
    if (sol.solved) sol.angles = angles_of(sol.pose);
    return sol;
  };
  auto opposite = [](double a, double b) { return (a <= 0.0) != (b <= 0.0); };
  // Bisection of a sign change to full precision.
  auto bisect = [&](Sample a, Sample b) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (a.theta + b.theta);
      if (mid == a.theta || mid == b.theta) break;
      const Sample m = sample(mid);
      if (!m.ok) break;
      if (m.f == 0.0) return finish(mid);
      if (opposite(a.f, m.f))
        b = m;
      else
        a = m;
    }
    return finish(std::fabs(a.f) <= std::fabs(b.f) ? a.theta : b.theta);
  };

  const Sample s0 = sample(0.0);
  if (!s0.ok) return sol;
  if (s0.f == 0.0) return finish(0.0);
  // Walk theta from the design in the direction that moves f toward zero.
  const double probe = 1e-6;
  const Sample up = sample(probe);
  const Sample down = sample(-probe);
  if (!up.ok || !down.ok) return sol;
  const bool rising = up.f > down.f;
  const double dir = (s0.f < 0.0) == rising ? 1.0 : -1.0;
  const double step = 1e-3;  // rad
  Sample prev2 = s0;
  Sample prev = s0;
  for (int i = 1; i * step < kPi; ++i) {
    const Sample cur = sample(dir * step * i);
    if (!cur.ok) {
      // Links stop closing between prev and cur: find the last closing
      // angle and see whether the target was passed before it.
      Sample good = prev;
      double bad = cur.theta;
      for (int n = 0; n < 200; ++n) {
        const double mid = 0.5 * (good.theta + bad);
        if (mid == good.theta || mid == bad) break;
        const Sample m = sample(mid);
        if (m.ok)
          good = m;
        else
          bad = mid;
      }
      if (opposite(s0.f, good.f)) return bisect(prev, good);
      return sol;
    }
    if (opposite(s0.f, cur.f)) return bisect(prev, cur);
    if (std::fabs(cur.f) > std::fabs(prev.f)) {
      // Passed an extremum of WC_y in (prev2, cur): golden-section search
      // for it, then the target is reachable only if the extremum passes it.
      const double sign = s0.f < 0.0 ? 1.0 : -1.0;  // maximise sign * f
      double a = prev2.theta;
      double b = cur.theta;
      const double r = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int n = 0; n < 200 && std::fabs(b - a) > 1e-15; ++n) {
        const double c = b - r * (b - a);
        const double d = a + r * (b - a);
        if (sign * sample(c).f > sign * sample(d).f)
          b = d;
        else
          a = c;
      }
      const Sample peak = sample(0.5 * (a + b));
      if (peak.ok && opposite(s0.f, peak.f)) return bisect(prev2, peak);
      return sol;
    }
    prev2 = prev;
    prev = cur;
  }
  return sol;
}

}  // namespace oracle
