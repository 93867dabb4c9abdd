#include "sweep/sweep.hpp"

namespace kingpin::host {
namespace {

double at(const std::optional<Range>& r, size_t i, int steps) {
  if (!r) return 0.0;
  return r->from + (r->to - r->from) * static_cast<double>(i) / steps;
}

size_t points(const SweepRequest& q) { return static_cast<size_t>(q.steps) + 1; }

}  // namespace

size_t sweep_size(const SweepRequest& q) { return q.grid ? points(q) * points(q) : points(q); }

Target<double> sweep_target(const SweepRequest& q, size_t i) {
  if (q.grid) return {at(q.travel, i / points(q), q.steps), at(q.rack, i % points(q), q.steps)};
  return {at(q.travel, i, q.steps), at(q.rack, i, q.steps)};
}

size_t sweep_line_length(const SweepRequest& q) { return q.grid ? points(q) : sweep_size(q); }

std::vector<SolvedRow<double>> sweep_exact(const Linkage<double>& k, const SweepRequest& q) {
  std::vector<SolvedRow<double>> rows;
  rows.reserve(sweep_size(q));
  sweep_solve(
      k, q, [](double v) { return v; }, k,
      [&rows](const SolvedRow<double>& row) { rows.push_back(row); });
  return rows;
}

}  // namespace kingpin::host
