// The human summary of a sweep (`--summary`), in the spirit of the seed
// paper's Tables 1-2: each characteristic's value and local gradient at
// design (travel 0, rack 0), and its range over the sweep.
#pragma once

#include <ostream>
#include <vector>

#include "common/central_difference.hpp"
#include "common/column_ranges.hpp"
#include "model/geometry_file.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_engines.hpp"
#include "sweep/sweep_record.hpp"

namespace kingpin::host {

// Design values and d/d(travel), d/d(rack) per mm by central difference
// (kGradientStep either side) with the same engine, for the inputs the
// request sweeps.
struct DesignPoint {
  SweepRecord value;
  bool has_travel = false;
  SweepRecord per_mm_travel;
  bool has_rack = false;
  SweepRecord per_mm_rack;
  // The front-view IC is at infinity at design or passes through it
  // within the difference's step: its gradients are left empty.
  bool ic_at_infinity = false;
};

DesignPoint design_point(Engine engine, const CornerDesign& design, const Linkage<double>& exact,
                         const SourceMap& source, const SweepRequest& request);

// The summary of a sweep, from its rows one at a time (memory does not grow
// with them): each characteristic's min/max, where the front-view instant
// centre passes through infinity (the arms' front-view lines turning
// through parallel between two consecutive rows of a line; rows without
// ball-joint columns, the table engine's, are never flagged) and the
// solver's worst row.
class SweepSummary {
 public:
  SweepSummary(const Hardpoints<double>& hardpoints, const SweepRequest& request);
  void add(const SweepRecord& row);
  void write(std::ostream& out, const DesignPoint& design) const;

 private:
  Hardpoints<double> h_;
  size_t line_;
  size_t rows_ = 0;
  ColumnRanges ranges_;
  int previous_turn_ = 0;  // in this grid line
  SweepRecord last_{};
  bool infinity_ = false;  // the first crossing: between these two rows
  SweepRecord infinity_before_{};
  SweepRecord infinity_after_{};
  bool solver_rows_ = false;  // the first row has iterations (not the table engine)
  double worst_iterations_ = 0.0;
  double worst_residual_ = 0.0;
};

}  // namespace kingpin::host
