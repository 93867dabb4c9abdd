#include "vehicle/vehicle_columns.hpp"

namespace kingpin::host {
namespace {

// Built once, before main (not on first use inside a caller's measured
// region, e.g. a leak-checked test).
const std::vector<std::string> kNames = [] {
  std::vector<std::string> c;
  for (const CarColumnInfo& k : kCarColumns) c.push_back(k.name);
  for (int k = 0; k < 4; ++k)
    for (const ColumnInfo& w : kColumns)
      if (in_wheel(w))
        c.push_back(std::string(corner_prefix(static_cast<CornerId>(k))) + "_" + w.name);
  for (const Axle a : {Axle::front, Axle::rear})
    for (const AxleColumnInfo& x : kAxleColumns)
      if (has_column(a, x))
        c.push_back(std::string(a == Axle::front ? "front_" : "rear_") + x.name);
  return c;
}();

}  // namespace

const std::vector<std::string>& vehicle_columns() { return kNames; }

}  // namespace kingpin::host
