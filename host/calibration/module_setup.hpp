// The four corners' tables for the module, from left-hand geometries:
// FL/RL from the front and rear, FR/RR their mirror images (the same tables:
// the module mirrors the rack) unless given geometries of their own. From
// corner files (--front/--rear/--fr/--rr) or from a vehicle file's wheels
// (vehicle/car_tables.hpp).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "model/geometry_file.hpp"
#include "module/module.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::host {

struct CornerFiles {
  std::string front;  // required
  std::string rear;
  std::string front_right;  // "" = mirror the front
  std::string rear_right;   // "" = mirror the rear
};

// The same, read: each right corner in the left-hand convention.
struct CornerGeometries {
  LoadedCorner front;
  std::optional<LoadedCorner> rear;
  std::optional<LoadedCorner> front_right;  // none: mirror the front
  std::optional<LoadedCorner> rear_right;   // none: mirror the rear
};

struct ModuleTables {
  std::array<std::shared_ptr<const tables::CornerTables>, 4> corner;  // FL, FR, RL, RR
  uint16_t geometry_id = 0;
  // The car's geometry for camber to the road (from a vehicle file with
  // both axles; none from corner files).
  std::shared_ptr<const module::VehicleGeometry> vehicle;
  // Attaches the tables, the geometry id and the vehicle to `m`.
  void apply(module::Module& m) const;
};

// Builds the tables (InputError / UnreachableError as the CLI reports them).
// The front geometries must have [rack]: a front corner steers.
ModuleTables build_module_tables(const CornerFiles& files);
ModuleTables build_module_tables(const CornerGeometries& corners);

}  // namespace kingpin::host
