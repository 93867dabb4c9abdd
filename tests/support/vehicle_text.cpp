#include "support/vehicle_text.hpp"

#include <cstdio>

namespace vehicle_text {
namespace {

// Axis index and sign of "+x", "-z", ...
void axis_of(const char* s, int& axis, double& sign) {
  sign = s[0] == '-' ? -1.0 : 1.0;
  axis = s[1] - 'x';
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string point(const kingpin::Vec3<double>& p) {
  return "[" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + "]";
}

// Corner frame -> body: x = Z + x_axle, y = side (X + half_track), z = Y.
kingpin::Vec3<double> body_of(const kingpin::Vec3<double>& c, const Axle& a, double side) {
  return {c.z + a.x, side * (c.x + a.half_track), c.y};
}

void write_side(std::string& out, const std::string& table, const Axle& a, double side,
                const Frame& f) {
  const kingpin::CornerGeometry<double>& g = a.left;
  const kingpin::Hardpoints<double>& h = g.points;
  auto p = [&](const kingpin::Vec3<double>& c) { return point(in_frame(body_of(c, a, side), f)); };
  out += "[" + table + ".hardpoints]\n";
  out += "upper_front = " + p(h.at(kingpin::PointId::upper_front)) + "\n";
  out += "upper_rear = " + p(h.at(kingpin::PointId::upper_rear)) + "\n";
  out += "upper_ball_joint = " + p(h.at(kingpin::PointId::upper_ball_joint)) + "\n";
  out += "lower_front = " + p(h.at(kingpin::PointId::lower_front)) + "\n";
  out += "lower_rear = " + p(h.at(kingpin::PointId::lower_rear)) + "\n";
  out += "lower_ball_joint = " + p(h.at(kingpin::PointId::lower_ball_joint)) + "\n";
  out += "tie_rod_inner = " + p(h.at(kingpin::PointId::tie_rod_inner)) + "\n";
  out += "tie_rod_outer = " + p(h.at(kingpin::PointId::tie_rod_outer)) + "\n";
  out += "wheel_centre = " + p(h.at(kingpin::PointId::wheel_centre)) + "\n";
  out += "[" + table + ".wheel]\nstatic_camber = " + number(a.camber_deg) +
         "\nstatic_toe = " + number(a.toe_deg) + "\nradius = " + number(g.wheel_radius) + "\n";
  if (g.has_damper) {
    out += "[" + table + ".damper]\nchassis = " + p(g.points.at(kingpin::PointId::damper_chassis)) +
           "\narm = \"" + (g.damper_carrier == kingpin::Body::upper_arm ? "upper" : "lower") +
           "\"\narm_point = " + p(g.points.at(kingpin::PointId::damper_arm_point)) + "\n";
  }
}

}  // namespace

kingpin::Vec3<double> in_frame(const kingpin::Vec3<double>& b, const Frame& f) {
  const char* roles[3] = {f.forward, f.left, f.up};
  const double body[3] = {b.x, b.y, b.z};
  double out[3] = {0, 0, 0};
  for (int r = 0; r < 3; ++r) {
    int axis = 0;
    double sign = 1.0;
    axis_of(roles[r], axis, sign);
    out[axis] = sign * body[r] + (r == 2 ? f.ground : 0.0);
  }
  return {out[0], out[1], out[2]};
}

std::string vehicle_toml(const Axle& front, const Axle* rear, const std::string& vehicle,
                         const Frame& frame) {
  std::string out = "[frame]\nforward = \"" + std::string(frame.forward) + "\"\nleft = \"" +
                    frame.left + "\"\nup = \"" + frame.up + "\"\nground = " + number(frame.ground) +
                    "\n[vehicle]\n" + vehicle + "\n";
  const Axle* axles[2] = {&front, rear};
  const char* names[2] = {"front", "rear"};
  for (int i = 0; i < 2; ++i) {
    const Axle* a = axles[i];
    if (a == nullptr) continue;
    write_side(out, names[i], *a, 1.0, frame);
    if (a->rack) {
      const kingpin::Vec3<double>& r = a->left.rack_axis;
      out += std::string("[") + names[i] + ".rack]\naxis = " +
             point(in_frame({r.z, r.x, r.y}, {frame.forward, frame.left, frame.up, 0.0})) + "\n";
    }
    if (a->mirror_right_explicitly)
      write_side(out, std::string(names[i]) + ".right", *a, -1.0, frame);
  }
  return out;
}

}  // namespace vehicle_text
