#include "calibration/table_accuracy.hpp"

#include <cmath>
#include <cstdio>

#include "common/fixed_convert.hpp"
#include "common/math_double.hpp"
#include "common/printf_string.hpp"
#include "common/unreachable_error.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/solver.hpp"

namespace kingpin::host {

int TableAccuracy::worst_quantity() const {
  int w = 0;
  for (int q = 1; q < tables::kQuantities; ++q)
    if (worst[q].error / to_double(tables::budget_of(tables::quantity_at(q))) >
        worst[w].error / to_double(tables::budget_of(tables::quantity_at(w))))
      w = q;
  return w;
}

double TableAccuracy::worst_share() const {
  const int q = worst_quantity();
  return worst[q].error / to_double(tables::budget_of(tables::quantity_at(q)));
}

namespace {

void note(TableAccuracy& acc, const tables::Estimate& e, const double (&exact)[tables::kQuantities],
          const Target<double>& at) {
  for (int q = 0; q < tables::kQuantities; ++q) {
    const double err = std::fabs(to_double(e.value[q]) - exact[q]);
    if (err > acc.worst[q].error) acc.worst[q] = {err, at.travel, at.rack};
  }
}

void march_or_throw(const Linkage<double>& k, Pose<double>& pose, const Target<double>& from,
                    const Target<double>& to) {
  if (march(k, pose, from, to).status != SolveStatus::ok) {
    throw UnreachableError(
        printf_string("tables: the accuracy check cannot solve travel %.3f mm, rack %.3f mm",
                      to.travel, to.rack));
  }
}

}  // namespace

TableAccuracy measure_accuracy(const Linkage<double>& k, const tables::CornerTables& t,
                               int per_interval) {
  TableAccuracy acc{};
  const tables::Domain& d = t.domain;
  const bool damper = d.input == tables::TravelInput::damper;
  const double design_length = damper ? damper_length(k, design_pose(k)) : 0.0;
  const double t0 = to_double(d.travel_min), t1 = to_double(d.travel_max);
  const double r0 = d.steered ? to_double(d.rack_min) : 0.0;
  const double r1 = d.steered ? to_double(d.rack_max) : 0.0;
  const int nt = tables::kTravelIntervals * per_interval;
  const int nr = d.steered ? tables::kRackIntervals * per_interval : 0;
  Pose<double> spine = design_pose(k);
  Target<double> spine_at = {0.0, 0.0};
  for (int i = 0; i <= nt; ++i) {
    const Target<double> on_spine = {t0 + (t1 - t0) * i / nt, 0.0};
    march_or_throw(k, spine, spine_at, on_spine);
    spine_at = on_spine;
    Pose<double> pose = spine;
    Target<double> at = spine_at;
    for (int j = 0; j <= nr; ++j) {
      const Target<double> next = {on_spine.travel, nr == 0 ? 0.0 : r0 + (r1 - r0) * j / nr};
      march_or_throw(k, pose, at, next);
      at = next;
      const Alignment<double> a = alignment(k, pose);
      const double exact[tables::kQuantities] = {a.camber_deg, a.toe_deg,  a.caster_deg,
                                                 a.kpi_deg,    a.scrub_mm, a.trail_mm};
      note(acc, tables::estimate(t, to_fixed(next.travel), to_fixed(next.rack)), exact, next);
      ++acc.samples;
      if (damper) {  // the same pose from its damper's exact length change
        const double length = damper_length(k, pose) - design_length;
        if (length < to_double(t.damper.length_min) || length > to_double(t.damper.length_max))
          continue;
        tables::Estimate e{};
        tables::estimate_reading_into(t, to_fixed(length), to_fixed(next.rack), e);
        note(acc, e, exact, next);
        bool clamped = false;
        const double travel =
            to_double(tables::wheel_travel(t, to_fixed(length), to_fixed(next.rack), clamped));
        acc.damper_travel_error =
            std::fmax(acc.damper_travel_error, std::fabs(travel - next.travel));
        ++acc.damper_samples;
      }
    }
  }
  return acc;
}

}  // namespace kingpin::host
