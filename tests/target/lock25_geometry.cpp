// tests/geometries/road_lock25.toml in Q39.24, as host::to_fixed() converts it.
#include "lock25_geometry.hpp"

namespace lock25_corner {

using F = kingpin::fixed::Fixed;

kingpin::CornerGeometry<F> geometry() {
  kingpin::CornerGeometry<F> g = {};
  g.points.at(kingpin::PointId::upper_front) = {F::from_raw(-5368709120), F::from_raw(7381975040),
                                                F::from_raw(1845493760)};
  g.points.at(kingpin::PointId::upper_rear) = {F::from_raw(-5452595200), F::from_raw(7214202880),
                                               F::from_raw(-2516582400)};
  g.points.at(kingpin::PointId::upper_ball_joint) = {
      F::from_raw(-1040187392), F::from_raw(7633633280), F::from_raw(-335544320)};
  g.points.at(kingpin::PointId::lower_front) = {F::from_raw(-6878658560), F::from_raw(2919235584),
                                                F::from_raw(2348810240)};
  g.points.at(kingpin::PointId::lower_rear) = {F::from_raw(-7046430720), F::from_raw(3019898880),
                                               F::from_raw(-3858759680)};
  g.points.at(kingpin::PointId::lower_ball_joint) = {
      F::from_raw(-352321536), F::from_raw(2852126720), F::from_raw(83886080)};
  g.points.at(kingpin::PointId::tie_rod_inner) = {F::from_raw(-6710886400), F::from_raw(3892314112),
                                                  F::from_raw(1006632960)};
  g.points.at(kingpin::PointId::tie_rod_outer) = {F::from_raw(-1174405120), F::from_raw(3892314112),
                                                  F::from_raw(973078528)};
  g.points.at(kingpin::PointId::wheel_centre) = {F::from_raw(-45386094), F::from_raw(5200738922),
                                                 F::from_raw(-79222)};
  g.spin_axis = {F::from_raw(16776552), F::from_raw(146407), F::from_raw(29281)};
  g.rack_axis = {F::from_raw(16777216), F::from_raw(0), F::from_raw(0)};
  g.wheel_radius = F::from_raw(5200936960);
  g.static_toe_deg = F::from_raw(1677722);
  g.has_track = true;
  g.track = F::from_raw(26004684800);
  g.has_damper = true;
  g.points.at(kingpin::PointId::damper_chassis) = {
      F::from_raw(-3523215360), F::from_raw(10737418240), F::from_raw(-1006632960)};
  g.points.at(kingpin::PointId::damper_arm_point) = {
      F::from_raw(-2516582400), F::from_raw(3103784960), F::from_raw(-671088640)};
  g.damper_carrier = kingpin::Body::lower_arm;
  return g;
}

kingpin::tables::Domain domain() {
  return {F::from_int(-50), F::from_int(50), F::from_int(-20), F::from_int(20), true};
}

}  // namespace lock25_corner
