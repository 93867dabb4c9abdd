#include "vehicle/vehicle_frame.hpp"

#include <cmath>

#include "model/input_limits.hpp"

namespace kingpin::host {

std::string VehicleFrame::name(int role) const {
  return std::string(sign[role] > 0 ? "+" : "-") + "xyz"[axis[role]];
}

bool parse_axis(const std::string& text, int& axis, double& sign) {
  if (text.size() != 2 || (text[0] != '+' && text[0] != '-')) return false;
  if (text[1] < 'x' || text[1] > 'z') return false;
  axis = text[1] - 'x';
  sign = text[0] == '+' ? 1.0 : -1.0;
  return true;
}

VehicleFrame read_frame(const TomlFields& f, const toml::table& root) {
  VehicleFrame frame;
  const toml::table* t = f.table(root, "frame", false);
  if (t == nullptr) return frame;
  f.only_keys(*t, "frame", {"forward", "left", "up", "ground"});
  const char* const roles[3] = {"forward", "left", "up"};
  int used_by[3] = {-1, -1, -1};
  for (int r = 0; r < 3; ++r) {
    const toml::node* n = f.find(*t, "frame", roles[r], true);
    const std::string key = std::string("frame.") + roles[r];
    const std::string text = f.text(*n, key);
    if (!parse_axis(text, frame.axis[r], frame.sign[r]))
      f.fail(TomlFields::line_of(*n), key,
             "expected \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\", got \"" + printable(text) +
                 "\"");
    const int other = used_by[frame.axis[r]];
    if (other >= 0)
      f.fail(TomlFields::line_of(*n), key,
             "\"" + text + "\" is the axis frame." + roles[other] + " already names (\"" +
                 frame.name(other) +
                 "\"): forward, left and up must be a signed permutation of "
                 "x, y and z");
    used_by[frame.axis[r]] = r;
  }
  if (const toml::node* n = t->get("ground")) {
    frame.ground = f.number(*n, "frame.ground");
    if (!(std::fabs(frame.ground) <= kMaxFileCoordinateMm))
      f.fail(TomlFields::line_of(*n), "frame.ground",
             "must lie within +-100000 mm (the ground's coordinate on the up axis)");
  }
  return frame;
}

PointMap corner_map(const VehicleFrame& frame, double side) {
  PointMap m;
  m.axis[0] = frame.axis[1];
  m.sign[0] = side * frame.sign[1];
  m.axis[1] = frame.axis[2];
  m.sign[1] = frame.sign[2];
  m.axis[2] = frame.axis[0];
  m.sign[2] = frame.sign[0];
  m.shift = {0.0, frame.sign[2] * frame.ground, 0.0};
  return m;
}

}  // namespace kingpin::host
