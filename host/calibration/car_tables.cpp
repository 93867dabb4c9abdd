#include "calibration/car_tables.hpp"

namespace kingpin::host {

CornerGeometries module_geometries(const Car& car) {
  CornerGeometries g;
  g.front = car.corner(CornerId::fl).file;
  const CornerModel& fr = car.corner(CornerId::fr);
  if (!fr.mirrored) g.front_right = fr.file;
  if (car.has(CornerId::rl)) {
    g.rear = car.corner(CornerId::rl).file;
    const CornerModel& rr = car.corner(CornerId::rr);
    if (!rr.mirrored) g.rear_right = rr.file;
  }
  return g;
}

}  // namespace kingpin::host
