#include "calibration/module_setup.hpp"

#include <stdexcept>

#include "calibration/host_tables.hpp"
#include "common/input_error.hpp"
#include "module/configure.hpp"

namespace kingpin::host {
namespace {

// A front corner steers: without [rack] its tables would have no rack axis
// and every RackPosition frame would be ignored for it.
// The tables of a corner read from a file, its messages naming the file's keys.
std::unique_ptr<tables::CornerTables> corner_tables(const LoadedCorner& g) {
  return build_corner_tables(g.design, build_linkage(g), g.source);
}

std::shared_ptr<const tables::CornerTables> build_steered(const LoadedCorner& g,
                                                          const char* option) {
  if (!g.design.steered)
    throw InputError(g.source.path + ": [" + g.source.hardpoints_prefix +
                     "rack]: missing table: " + option +
                     " takes a steered corner (give its rack axis; an unsteered corner goes "
                     "to --rear)");
  return corner_tables(g);
}

}  // namespace

ModuleTables build_module_tables(const CornerFiles& f) {
  if (f.front.empty())
    throw InputError("--front: a front corner geometry is required (or --car CAR.toml)");
  if (f.rear.empty() && !f.rear_right.empty())
    throw InputError("--rr needs --rear (the rear-left corner)");
  CornerGeometries g;
  g.front = load_geometry(f.front);
  if (!f.front_right.empty()) g.front_right = load_geometry(f.front_right);
  if (!f.rear.empty()) g.rear = load_geometry(f.rear);
  if (!f.rear_right.empty()) g.rear_right = load_geometry(f.rear_right);
  return build_module_tables(g);
}

ModuleTables build_module_tables(const CornerGeometries& g) {
  ModuleTables t;
  t.corner[0] = build_steered(g.front, "--front");
  t.corner[1] = g.front_right ? build_steered(*g.front_right, "--fr") : t.corner[0];
  if (g.rear) {
    t.corner[2] = corner_tables(*g.rear);
    t.corner[3] = g.rear_right ? corner_tables(*g.rear_right) : t.corner[2];
  }
  uint16_t id = 0xFFFF;
  for (const auto& c : t.corner)
    if (c) id = module::tables_id(*c, id);
  t.geometry_id = id;
  return t;
}

void ModuleTables::apply(module::Module& m) const {
  for (int i = 0; i < 4; ++i)
    m.set_corner(static_cast<can::Corner>(i), corner[static_cast<size_t>(i)].get());
  m.set_geometry_id(geometry_id);
  if (!m.set_vehicle(vehicle.get()))  // attach_vehicle() checked it
    throw std::logic_error("the module refused the car's geometry");
}

}  // namespace kingpin::host
