// Writing a corner geometry file (the format parse_geometry() reads) from a
// corner design: what `kingpin corner` makes of a vehicle file's wheel.
// Numbers are written in their shortest form that reads back as the same
// double, so the file written is the corner solved, bit for bit.
#pragma once

#include <ostream>
#include <string>

#include "model/corner_design.hpp"

namespace kingpin::host {

// `comment`: lines put at the top as TOML comments.
void write_geometry(std::ostream& out, const CornerDesign& g, const std::string& comment);

// The shortest decimal that reads back as `v`.
std::string shortest_decimal(double v);

}  // namespace kingpin::host
