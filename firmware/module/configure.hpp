// configure(geometry, domain): checks a corner's geometry and builds its
// tables with the fixed-point solver, once, into caller-provided static
// storage, then checks them against the exact solver (build_tables.hpp).
#pragma once

#include <stdint.h>

#include "fixed/fixed.hpp"
#include "kinematics/corner_geometry.hpp"
#include "kinematics/linkage.hpp"
#include "module/vehicle_geometry.hpp"
#include "tables/build_tables.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::module {

enum class ConfigureStatus : uint8_t {
  ok,
  bad_geometry,          // see `geometry` for the fault and the points at fault
  bad_domain,            // min >= max
  unreachable,           // a grid node or check point cannot be solved: see `build`
  out_of_range,          // a characteristic does not fit the tables: see `build`
  over_budget,           // the tables miss the accuracy budget: see `build.accuracy`
                         // for the worst error and where (do not use them)
  damper_not_monotonic,  // a damper sensor whose length does not track the
                         // travel one way over the domain (tables::kMinDamperRatePerMille)
  no_damper,             // a damper sensor on a geometry without a damper
};

struct ConfigureResult {
  ConfigureStatus status;
  GeometryCheck<fixed::Fixed> geometry;
  tables::BuildResult build;
};

ConfigureResult configure(const CornerGeometry<fixed::Fixed>& geometry,
                          const tables::Domain& domain, tables::CornerTables& out);

// A 16-bit identity of configured tables (CRC-16/CCITT-FALSE over their
// domain and coefficients, and a damper sensor's table), for
// ModuleStatus.GeometryId.
uint16_t tables_id(const tables::CornerTables& t, uint16_t seed = 0xFFFF);

// The same CRC continued over the car's geometry (Module::set_vehicle): with
// camber to the road, GeometryId then tells apart two cars of the same
// corners on other tracks or wheelbases.
uint16_t vehicle_id(const VehicleGeometry& v, uint16_t crc);

}  // namespace kingpin::module
