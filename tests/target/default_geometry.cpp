// examples/fs_front.toml in Q39.24, as host::to_fixed() converts it.
#include "default_geometry.hpp"

namespace default_corner {

using F = kingpin::fixed::Fixed;

kingpin::CornerGeometry<F> geometry() {
  kingpin::CornerGeometry<F> g = {};
  g.points.at(kingpin::PointId::upper_front) = {F::from_raw(-5536481280), F::from_raw(4865392640),
                                                F::from_raw(1677721600)};
  g.points.at(kingpin::PointId::upper_rear) = {F::from_raw(-5536481280), F::from_raw(4697620480),
                                               F::from_raw(-2013265920)};
  g.points.at(kingpin::PointId::upper_ball_joint) = {
      F::from_raw(-587202560), F::from_raw(5368709120), F::from_raw(-167772160)};
  g.points.at(kingpin::PointId::lower_front) = {F::from_raw(-6039797760), F::from_raw(2013265920),
                                                F::from_raw(2013265920)};
  g.points.at(kingpin::PointId::lower_rear) = {F::from_raw(-6039797760), F::from_raw(2097152000),
                                               F::from_raw(-2181038080)};
  g.points.at(kingpin::PointId::lower_ball_joint) = {
      F::from_raw(-335544320), F::from_raw(1929379840), F::from_raw(83886080)};
  g.points.at(kingpin::PointId::tie_rod_inner) = {F::from_raw(-6039797760), F::from_raw(2634022912),
                                                  F::from_raw(1174405120)};
  g.points.at(kingpin::PointId::tie_rod_outer) = {F::from_raw(-754974720), F::from_raw(2684354560),
                                                  F::from_raw(1174405120)};
  g.points.at(kingpin::PointId::wheel_centre) = {F::from_raw(-66769209), F::from_raw(3825205248),
                                                 F::from_raw(0)};
  g.spin_axis = {F::from_raw(16774661), F::from_raw(292803), F::from_raw(0)};
  g.rack_axis = {F::from_raw(16777216), F::from_raw(0), F::from_raw(0)};
  g.wheel_radius = F::from_raw(3825787934);
  g.static_toe_deg = F();
  g.has_track = true;
  g.track = F::from_int(1200);
  g.has_damper = true;
  g.points.at(kingpin::PointId::damper_chassis) = {
      F::from_raw(-4194304000), F::from_raw(8053063680), F::from_raw(-167772160)};
  g.points.at(kingpin::PointId::damper_arm_point) = {
      F::from_raw(-1006632960), F::from_raw(2097152000), F::from_raw(-83886080)};
  g.damper_carrier = kingpin::Body::lower_arm;
  return g;
}

kingpin::tables::Domain domain() {
  return {F::from_int(-60), F::from_int(60), F::from_int(-20), F::from_int(20), true};
}

}  // namespace default_corner
