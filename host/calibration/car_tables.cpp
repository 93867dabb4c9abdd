#include "calibration/car_tables.hpp"

namespace kingpin::host {

namespace {

LoadedCorner loaded(const CornerModel& m) { return {m.design, m.source}; }

}  // namespace

CornerGeometries module_geometries(const Car& car) {
  CornerGeometries g;
  g.front = loaded(car.corner(CornerId::fl));
  const CornerModel& fr = car.corner(CornerId::fr);
  if (!fr.mirrored) g.front_right = loaded(fr);
  if (car.has(CornerId::rl)) {
    g.rear = loaded(car.corner(CornerId::rl));
    const CornerModel& rr = car.corner(CornerId::rr);
    if (!rr.mirrored) g.rear_right = loaded(rr);
  }
  return g;
}

}  // namespace kingpin::host
