// The real-time tables of a geometry file, built on the host with the
// core's own configure(): the domain from [tables] (or the defaults), the
// core's own accuracy check, the host's dense one against the exact double
// solver, and errors as the CLI reports them.
#pragma once

#include <memory>
#include <string>

#include "calibration/table_accuracy.hpp"
#include "model/geometry_file.hpp"
#include "module/configure.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::host {

constexpr double kDefaultTableTravelMm = 50.0;  // +- when [tables] travel is absent
constexpr double kDefaultTableRackMm = 20.0;    // +- when [tables] rack is absent
constexpr int kDenseSamplesPerInterval = 8;     // the host's check, per cell per axis

// A steered corner has a [rack] table; a rear corner has none and its
// tables cover travel only.
tables::Domain table_domain(const CornerDesign& design);

// The tables as configure() built them, its verdict (ok or over_budget),
// and the dense check of them against the exact double solver.
struct CornerTablesReport {
  std::unique_ptr<tables::CornerTables> tables;
  module::ConfigureResult configured;
  TableAccuracy dense;
  // Both checks find every quantity within its budget.
  bool within_budget() const;
  // "toe off by 1.13e-02 deg (budget 0.005 deg) at travel ..., rack ..."
  // for the check that found the larger share of the budget.
  std::string worst_text() const;
};

// configure() of `design` into fresh storage, then the dense check against
// `exact`, its double model (build_linkage()), with `samples` per cell per
// axis. Throws InputError for a bad geometry or domain, UnreachableError for
// a point the linkage cannot reach, naming the keys `source` gives; tables
// over the budget are returned.
CornerTablesReport configure_corner_tables(const CornerDesign& design, const Linkage<double>& exact,
                                           const SourceMap& source,
                                           int samples = kDenseSamplesPerInterval);

// For the commands that use the tables: as configure_corner_tables(), and
// InputError when they miss the budget (either check), with the worst error
// and where.
std::unique_ptr<tables::CornerTables> build_corner_tables(const CornerDesign& design,
                                                          const Linkage<double>& exact,
                                                          const SourceMap& source);

}  // namespace kingpin::host
