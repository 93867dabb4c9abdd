// How far a corner's tables are from the exact solver: sampled densely
// across the domain (cell edges and interiors), worst error per quantity;
// for a damper sensor from both the travel and the damper's length.
#pragma once

#include "kinematics/linkage.hpp"
#include "model/geometry_file.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::host {

struct WorstError {
  double error;   // degrees or mm
  double travel;  // where
  double rack;
};

struct TableAccuracy {
  WorstError worst[tables::kQuantities];
  int samples;
  // A damper sensor: the estimates from each sample's exact damper length
  // count too (damper_samples of them, where the damper table spans it),
  // and the worst wheel travel the damper table gave, off the exact, mm.
  int damper_samples;
  double damper_travel_error;
  // The quantity with the largest share of its budget, and that share
  // (1: on the budget).
  int worst_quantity() const;
  double worst_share() const;
};

// `per_interval` samples per grid interval along each axis.
TableAccuracy measure_accuracy(const Linkage<double>& exact, const tables::CornerTables& t,
                               int per_interval);

}  // namespace kingpin::host
