// `--plot`: the seed paper's figures (camber, toe and caster against wheel
// travel; steer and tie-rod outer X and Z against rack), described as a
// view::Figure for a back end to draw.
#pragma once

#include <fstream>
#include <string>

#include "common/scratch_dir.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_csv.hpp"
#include "sweep/sweep_record.hpp"
#include "view/figure.hpp"

namespace kingpin::host {

// Rows go to a scratch data file as they come; figure() then describes the
// page over it (the data lives as long as this object). std::runtime_error
// when the data cannot be written.
class SweepPlot {
 public:
  SweepPlot(std::string title, const SweepRequest& request);
  void add(const SweepRecord& row) { csv_.row(row); }
  view::Figure figure();

 private:
  std::string title_;
  SweepRequest request_;
  ScratchDir dir_;
  std::string data_;
  std::ofstream data_file_;
  SweepCsvWriter csv_;
};

}  // namespace kingpin::host
