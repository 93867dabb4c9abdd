#include "model/geometry_writer.hpp"

#include <charconv>
#include <sstream>
#include <string>

namespace kingpin::host {
namespace {

std::string point(const Vec3<double>& p) {
  return "[" + shortest_decimal(p.x) + ", " + shortest_decimal(p.y) + ", " + shortest_decimal(p.z) +
         "]";
}

}  // namespace

std::string shortest_decimal(double v) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v);
  std::string s(buf, r.ptr);
  // A TOML float needs a '.' or an exponent; "1e+20" reads, "300" would be an integer.
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

void write_geometry(std::ostream& out, const CornerDesign& g, const std::string& comment) {
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    out << (line.empty() ? "#" : "# " + line) << '\n';
  const CornerGeometry<double>& c = g.geometry;
  const Hardpoints<double>& h = c.points;
  out << "\n[hardpoints]\n";
  for (int i = 0; i < kHardpointCount; ++i) {
    std::string name = kPoints[i].name;
    name.resize(16, ' ');  // the longest, upper_ball_joint
    out << name << " = " << point(h.at(kPoints[i].id)) << '\n';
  }
  out << "\n[wheel]\n"
      << "static_camber = " << shortest_decimal(g.static_camber_deg) << '\n'
      << "static_toe    = " << shortest_decimal(c.static_toe_deg) << '\n'
      << "radius        = " << shortest_decimal(c.wheel_radius) << '\n';
  if (g.steered) out << "\n[rack]\naxis = " << point(g.rack_axis_given) << '\n';
  if (c.has_track) out << "\n[vehicle]\ntrack = " << shortest_decimal(c.track) << '\n';
  if (c.has_damper)
    out << "\n[damper]\n"
        << "chassis   = " << point(c.points.at(PointId::damper_chassis)) << '\n'
        << "arm       = \"" << (c.damper_carrier == Body::upper_arm ? "upper" : "lower") << "\"\n"
        << "arm_point = " << point(c.points.at(PointId::damper_arm_point)) << '\n';
  if (g.table_travel || g.table_rack) {
    out << "\n[tables]\n";
    if (g.table_travel)
      out << "travel = [" << shortest_decimal(g.table_travel->min) << ", "
          << shortest_decimal(g.table_travel->max) << "]\n";
    if (g.table_rack)
      out << "rack   = [" << shortest_decimal(g.table_rack->min) << ", "
          << shortest_decimal(g.table_rack->max) << "]\n";
  }
  if (g.sensor == tables::TravelInput::damper) out << "\n[sensor]\nkind = \"damper\"\n";
}

}  // namespace kingpin::host
