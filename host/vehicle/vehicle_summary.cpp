#include "vehicle/vehicle_summary.hpp"

#include <algorithm>
#include <cstdio>

#include "common/central_difference.hpp"
#include "common/format_fixed.hpp"

namespace kingpin::host {
namespace {

struct Quantity {
  const char* label;
  const char* column;  // after the corner's prefix
};

constexpr Quantity kCornerQuantities[] = {
    {"travel (mm)", "travel_mm"},
    {"camber (deg)", "camber_deg"},
    {"camber to ground (deg)", "camber_ground_deg"},
    {"toe (deg)", "toe_deg"},
    {"steer (deg)", "steer_deg"},
    {"caster (deg)", "caster_deg"},
    {"kpi (deg)", "kpi_deg"},
    {"scrub (mm)", "scrub_mm"},
    {"trail (mm)", "trail_mm"},
    {"scrub, heading (mm)", "scrub_heading_mm"},
    {"trail, heading (mm)", "trail_heading_mm"},
    {"motion ratio (-)", "motion_ratio"},
};

struct AxleQuantity {
  Axle axle;
  const char* label;
  const char* column;
};

constexpr AxleQuantity kAxleQuantities[] = {
    {Axle::front, "front roll centre height (mm)", "front_rc_height_mm"},
    {Axle::front, "front roll centre lateral (mm)", "front_rc_lateral_mm"},
    {Axle::front, "front track (mm)", "front_track_mm"},
    {Axle::front, "front Ackermann (%)", "front_ackermann_pct"},
    {Axle::front, "front anti-dive (%)", "front_anti_dive_pct"},
    {Axle::front, "front anti-lift (%)", "front_anti_lift_pct"},
    {Axle::rear, "rear roll centre height (mm)", "rear_rc_height_mm"},
    {Axle::rear, "rear roll centre lateral (mm)", "rear_rc_lateral_mm"},
    {Axle::rear, "rear track (mm)", "rear_track_mm"},
    {Axle::rear, "rear anti-lift (%)", "rear_anti_lift_pct"},
    {Axle::rear, "rear anti-squat (%)", "rear_anti_squat_pct"},
};

// The request for one input at design - h, design, design + h.
VehicleRequest around_design(Range VehicleRequest::*input) {
  VehicleRequest q;
  q.steps = 2;
  q.*input = {true, -kGradientStep, kGradientStep};
  return q;
}

std::string number(const std::optional<double>& v, int decimals) {
  return v ? format_fixed(*v, decimals) : "";
}

}  // namespace

VehicleDesignPoint vehicle_design_point(const Car& car, const VehicleRequest& q) {
  VehicleDesignPoint p;
  p.value = record_of(evaluate(car, 0, VehicleInputs{}, design_state(car)));
  const struct {
    Range VehicleRequest::*input;
    const char* per;
  } inputs[] = {{&VehicleRequest::heave, "per mm heave"},  {&VehicleRequest::roll, "per deg roll"},
                {&VehicleRequest::pitch, "per deg pitch"}, {&VehicleRequest::rack, "per mm rack"},
                {&VehicleRequest::steer, "per deg steering"}};
  for (const auto& in : inputs) {
    if (!swept(q.*in.input)) continue;
    const std::vector<VehicleRecord> three = records_of(run_vehicle(car, around_design(in.input)));
    p.slopes.push_back({in.per, central_difference(three[0], three[2])});
  }
  return p;
}

VehicleSummary::VehicleSummary() : ranges_(vehicle_columns().size()) {}

void VehicleSummary::add(const VehicleRecord& r) {
  ranges_.add(r);
  ++rows_;
  for (int k = 0; k < 4; ++k) {
    static const size_t columns[4][2] = {
        {vehicle_column("fl_iterations"), vehicle_column("fl_residual_mm")},
        {vehicle_column("fr_iterations"), vehicle_column("fr_residual_mm")},
        {vehicle_column("rl_iterations"), vehicle_column("rl_residual_mm")},
        {vehicle_column("rr_iterations"), vehicle_column("rr_residual_mm")}};
    const std::optional<double>& it = r[columns[k][0]];
    const std::optional<double>& res = r[columns[k][1]];
    if (it) worst_iterations_ = std::max(worst_iterations_, static_cast<int>(*it));
    if (res) worst_residual_ = std::max(worst_residual_, *res);
  }
}

void VehicleSummary::write(std::ostream& out, const Car& car, const VehicleDesignPoint& design) const {
  if (rows_ == 0) return;
  std::string head = padded("characteristic", -34) + " " + padded("at design", 12);
  for (const VehicleSlope& s : design.slopes) head += " " + padded(s.per, 16);
  out << head << " " << padded("min", 12) << " " << padded("max", 12) << '\n';
  auto row = [&](const std::string& label, size_t col) {
    std::string text = padded(label, -34) + " " + padded(design.value[col] ? number(design.value[col], 4) : "n/a", 12);
    for (const VehicleSlope& s : design.slopes) text += " " + padded(number(s.slope[col], 6), 16);
    if (ranges_.any(col))
      text += " " + padded(format_fixed(ranges_.min(col), 4), 12) + " " + padded(format_fixed(ranges_.max(col), 4), 12);
    else
      text += " " + padded("n/a", 12);
    out << text << '\n';
  };
  for (int k = 0; k < 4; ++k) {
    const CornerId id = static_cast<CornerId>(k);
    if (!car.has(id)) continue;
    for (const Quantity& q : kCornerQuantities)
      row(std::string(corner_prefix(id)) + " " + q.label,
          vehicle_column(std::string(corner_prefix(id)) + "_" + q.column));
  }
  for (const AxleQuantity& q : kAxleQuantities)
    if (car.axle(q.axle).present) row(q.label, vehicle_column(q.column));
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu poses; wheels: at most %d corner iterations per pose, worst residual %.2e mm; "
                "gradients by central difference of +-%g (mm or deg) at design\n",
                rows_, worst_iterations_, worst_residual_, kGradientStep);
  out << line;
}

}  // namespace kingpin::host
