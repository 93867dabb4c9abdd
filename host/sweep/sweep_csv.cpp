#include "sweep/sweep_csv.hpp"

#include <string>

#include "common/csv_number.hpp"

namespace kingpin::host {

int csv_position(Column c) {
  int n = 0;
  for (const ColumnInfo& k : kColumns) {
    if (!in_sweep(k)) continue;
    ++n;
    if (k.id == c) break;
  }
  return n;
}

void SweepCsvWriter::row(const SweepRecord& r) {
  if (!header_written_) {
    header_written_ = true;
    line_.clear();
    for (const ColumnInfo& c : kColumns)
      if (in_sweep(c)) line_ += (line_.empty() ? "" : ",") + std::string(c.name);
    out_ << line_ << '\n';
  }
  line_.clear();
  bool first = true;
  for (const ColumnInfo& c : kColumns) {
    if (!in_sweep(c)) continue;
    if (!first) line_ += ',';
    first = false;
    if (const std::optional<double>& v = r[c.id]) append_csv_number(line_, *v);
  }
  out_ << line_ << '\n';
}

}  // namespace kingpin::host
