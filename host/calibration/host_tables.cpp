#include "calibration/host_tables.hpp"

#include <cstdio>
#include <string>

#include "common/fixed_convert.hpp"
#include "common/input_error.hpp"
#include "common/printf_string.hpp"
#include "common/unreachable_error.hpp"
#include "module/configure.hpp"
#include "tables/build_tables.hpp"

namespace kingpin::host {
namespace {

const char* const kNames[tables::kQuantities] = {"camber", "toe",   "caster",
                                                 "kpi",    "scrub", "trail"};

bool is_length(int q) { return tables::is_length(tables::quantity_at(q)); }

double budget(int q) { return to_double(tables::budget_of(tables::quantity_at(q))); }

std::string worst_of(int q, double error, double travel, double rack, const char* check) {
  return printf_string("%s off by %.2e %s (budget %g %s) at travel %.2f mm, rack %.2f mm (%s)",
                       kNames[q], error, is_length(q) ? "mm" : "deg", budget(q),
                       is_length(q) ? "mm" : "deg", travel, rack, check);
}

}  // namespace

tables::Domain table_domain(const CornerDesign& g) {
  const Interval travel =
      g.table_travel.value_or(Interval{-kDefaultTableTravelMm, kDefaultTableTravelMm});
  const Interval rack = g.table_rack.value_or(Interval{-kDefaultTableRackMm, kDefaultTableRackMm});
  const bool steered = g.steered;
  return {to_fixed(travel.min),
          to_fixed(travel.max),
          steered ? to_fixed(rack.min) : fixed::Fixed(),
          steered ? to_fixed(rack.max) : fixed::Fixed(),
          steered,
          g.sensor};
}

bool CornerTablesReport::within_budget() const {
  return configured.status == module::ConfigureStatus::ok && dense.worst_share() <= 1.0;
}

std::string CornerTablesReport::worst_text() const {
  const tables::Accuracy& a = configured.build.accuracy;
  const double core_share = to_double(a.error[a.worst]) / budget(a.worst);
  if (core_share > dense.worst_share())
    return worst_of(a.worst, to_double(a.error[a.worst]), to_double(a.travel[a.worst]),
                    to_double(a.rack[a.worst]), "the core's check");
  const int q = dense.worst_quantity();
  const WorstError& w = dense.worst[q];
  return worst_of(q, w.error, w.travel, w.rack, "the dense check");
}

CornerTablesReport configure_corner_tables(const CornerDesign& g, const Linkage<double>& exact,
                                           const SourceMap& source, int samples) {
  CornerTablesReport r;
  r.tables = std::make_unique<tables::CornerTables>();
  const tables::Domain d = table_domain(g);
  r.configured = module::configure(to_fixed(g.geometry), d, *r.tables);
  const tables::BuildResult& b = r.configured.build;
  const std::string where =
      printf_string("travel %.2f mm, rack %.2f mm", to_double(b.travel), to_double(b.rack));
  switch (r.configured.status) {
    case module::ConfigureStatus::ok:
    case module::ConfigureStatus::over_budget:
      break;
    case module::ConfigureStatus::bad_geometry:
      throw InputError(source.path + ": the fixed-point core rejects this geometry (fault " +
                       std::to_string(static_cast<int>(r.configured.geometry.fault)) + ")");
    case module::ConfigureStatus::bad_domain:
      throw InputError(source.path + ": tables: the domain is empty (min must be less than max)");
    case module::ConfigureStatus::unreachable:
      throw UnreachableError(source.path + ": tables: the point at " + std::string(where) +
                             " cannot be solved (a link cannot close there, or the linkage "
                             "locks): narrow [tables] travel or rack");
    case module::ConfigureStatus::out_of_range:
      throw InputError(source.path + ": tables: a characteristic at " + std::string(where) +
                       " does not fit the tables' range (|value| < 32768)");
    case module::ConfigureStatus::damper_not_monotonic:
      throw InputError(source.path + ":" + std::to_string(source.sensor_line) + ": " +
                       source.sensor_prefix +
                       "sensor.kind: the damper's length does not change one way with wheel "
                       "travel over the tables' domain (at least " +
                       std::to_string(tables::kMinDamperRatePerMille) +
                       " mm per 1000 mm everywhere), so it cannot stand for the travel: narrow "
                       "[tables] travel or measure wheel travel" +
                       source.fault_note);
    case module::ConfigureStatus::no_damper:  // (the geometry file refuses it first)
      throw InputError(source.path + ":" + std::to_string(source.sensor_line) + ": " +
                       source.sensor_prefix +
                       "sensor.kind: \"damper\" on a corner without a damper" + source.fault_note);
  }
  r.dense = measure_accuracy(exact, *r.tables, samples);
  return r;
}

std::unique_ptr<tables::CornerTables> build_corner_tables(const CornerDesign& g,
                                                          const Linkage<double>& exact,
                                                          const SourceMap& source) {
  CornerTablesReport r = configure_corner_tables(g, exact, source);
  if (!r.within_budget())
    throw InputError(source.path + ": tables: the real-time tables miss the accuracy budget: " +
                     r.worst_text() + "; narrow [tables] travel or rack");
  return std::move(r.tables);
}

}  // namespace kingpin::host
