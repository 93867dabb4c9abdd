// The sweep's CSV: one header row with the documented column names, one row
// per pose, empty fields where a value does not exist. Rows are written as
// they come, the header before the first.
#pragma once

#include <ostream>
#include <string>

#include "sweep/sweep_record.hpp"

namespace kingpin::host {

// Where column c (one the sweep carries) lies in the CSV: its field,
// counting from 1.
int csv_position(Column c);

class SweepCsvWriter {
 public:
  explicit SweepCsvWriter(std::ostream& out) : out_(out) {}
  void row(const SweepRecord& r);

 private:
  std::ostream& out_;
  bool header_written_ = false;
  std::string line_;
};

}  // namespace kingpin::host
