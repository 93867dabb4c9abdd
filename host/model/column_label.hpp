// The words a registry row (model/characteristic.hpp, the vehicle's
// vehicle/vehicle_columns.hpp) is shown with: `Info` is any row with label,
// unit and sense.
#pragma once

#include <string>

namespace kingpin::host {

// "camber (deg)": a summary's label.
template <typename Info>
std::string summary_label(const Info& c) {
  return std::string(c.label) + " (" + c.unit + ")";
}

// "toe (deg, toe-in +)": a plot axis, with the sign convention if any.
template <typename Info>
std::string axis_label(const Info& c) {
  return std::string(c.label) + " (" + c.unit + (c.sense ? std::string(", ") + c.sense : "") + ")";
}

}  // namespace kingpin::host
