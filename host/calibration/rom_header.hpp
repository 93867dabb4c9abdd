// `kingpin tables --emit-cpp`: a corner's real-time tables as a C++ header
// to link into ROM as const data (kingpin::rom::NAME and NAME_geometry_id).
// File names reach the header only inside // comments, escaped
// (comment_text), so no user string becomes C++.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "tables/corner_tables.hpp"

namespace kingpin::host {

// The six tabled quantities, in tables::Quantity order, and their units.
extern const char* const kTableQuantityNames[tables::kQuantities];
extern const char* const kTableQuantityUnits[tables::kQuantities];

// Why `name` cannot be the header's identifier, or "" when it can.
std::string rom_identifier_problem(const std::string& name);

// "examples/fs-front.toml" -> "fs_front", and with a wheel's suffix
// ("examples/fs_car.toml", "fr") "fs_car_fr": a usable identifier.
std::string rom_identifier_from(const std::string& path, const std::string& suffix = "");

// The header for tables `t` with GeometryId `id`, named `name` (a usable
// identifier); `arguments`: what `kingpin tables` was given for the corner
// ("FILE" or "--car CAR --corner fr"); `source`: the corner.
void write_rom_header(std::ostream& out, const std::string& name, const std::string& arguments,
                      const std::string& source, const tables::CornerTables& t, uint16_t id);

}  // namespace kingpin::host
