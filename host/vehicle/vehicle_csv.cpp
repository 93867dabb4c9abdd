#include "vehicle/vehicle_csv.hpp"

#include <string>

#include "common/csv_number.hpp"

namespace kingpin::host {

void write_vehicle_csv_header(std::ostream& out) {
  std::string line;
  for (const std::string& name : vehicle_columns()) line += (line.empty() ? "" : ",") + name;
  out << line << '\n';
}

void write_vehicle_csv_row(std::ostream& out, const VehicleRecord& r) {
  std::string line;
  for (size_t i = 0; i < r.values().size(); ++i) {
    if (i > 0) line += ',';
    if (const std::optional<double>& v = r.values()[i]) append_csv_number(line, *v);
  }
  out << line << '\n';
}

void write_vehicle_csv(std::ostream& out, const std::vector<VehicleRecord>& rows) {
  write_vehicle_csv_header(out);
  for (const VehicleRecord& r : rows) write_vehicle_csv_row(out, r);
}

}  // namespace kingpin::host
