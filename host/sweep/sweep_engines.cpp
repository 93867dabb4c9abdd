#include "sweep/sweep_engines.hpp"

#include "calibration/host_tables.hpp"
#include "common/fixed_convert.hpp"
#include "common/input_error.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/make_linkage.hpp"
#include "tables/corner_tables.hpp"

namespace kingpin::host {
namespace {

void sweep_fixed(const CornerDesign& design, const Linkage<double>& exact, const SourceMap& source,
                 const SweepRequest& q, const SweepRowSink& on_row) {
  Linkage<fixed::Fixed> k{};
  if (make_linkage(to_fixed(design.geometry), k).fault != GeometryFault::none)
    throw InputError(source.path + ": the fixed-point core rejects this geometry");
  const auto convert = [](double v) { return to_fixed(v); };
  sweep_solve(k, q, convert, exact, [&on_row](const SolvedRow<fixed::Fixed>& row) {
    on_row(record_of({row.step, row.target, to_double(row.values), row.iterations}));
  });
}

size_t sweep_table(const CornerDesign& design, const Linkage<double>& exact,
                   const SourceMap& source, const SweepRequest& q, const SweepRowSink& on_row) {
  const std::unique_ptr<tables::CornerTables> t = build_corner_tables(design, exact, source);
  size_t clamped = 0;
  const size_t count = sweep_size(q);
  for (size_t i = 0; i < count; ++i) {
    const Target<double> target = sweep_target(q, i);
    const tables::Estimate e = tables::estimate(*t, to_fixed(target.travel), to_fixed(target.rack));
    if (e.travel_clamped || e.rack_clamped) ++clamped;
    on_row(record_of(static_cast<int>(i), target, e));
  }
  return clamped;
}

}  // namespace

Engine parse_engine(const std::string& name) {
  if (name == "double") return Engine::exact_double;
  if (name == "fixed") return Engine::fixed_point;
  if (name == "table") return Engine::table;
  throw InputError("--engine " + name + ": expected double, fixed or table");
}

EngineSweep run_sweep(Engine engine, const CornerDesign& design, const Linkage<double>& exact,
                      const SourceMap& source, const SweepRequest& q, const SweepRowSink& on_row) {
  if (q.rack && !design.steered)
    throw InputError(source.path +
                     ": --rack: the corner has no [rack] table (a rear corner's "
                     "toe link does not move); add [rack] to steer it");
  EngineSweep out;
  out.rows = sweep_size(q);
  switch (engine) {
    case Engine::exact_double:
      sweep_solve(
          exact, q, [](double v) { return v; }, exact,
          [&on_row](const SolvedRow<double>& row) { on_row(record_of(row)); });
      break;
    case Engine::fixed_point:
      sweep_fixed(design, exact, source, q, on_row);
      break;
    case Engine::table:
      out.clamped_rows = sweep_table(design, exact, source, q, on_row);
      break;
  }
  return out;
}

}  // namespace kingpin::host
