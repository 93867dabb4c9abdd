#include "common/fixed_convert.hpp"

#include "fixed/fixed_math.hpp"

namespace kingpin::host {

fixed::Fixed to_fixed(double v) {
  if (std::isnan(v)) throw std::domain_error("NaN has no fixed-point value");
  const double scaled = v * static_cast<double>(fixed::Fixed::kOne);
  constexpr double kLimit = 9.2e18;  // just inside INT64_MAX
  if (scaled >= kLimit) return fixed::Fixed::from_raw(fixed::Fixed::kMaxRaw);
  if (scaled <= -kLimit) return fixed::Fixed::from_raw(fixed::Fixed::kMinRaw);
  return fixed::Fixed::from_raw(static_cast<int64_t>(std::llround(scaled)));
}

CornerGeometry<fixed::Fixed> to_fixed(const CornerGeometry<double>& g) {
  CornerGeometry<fixed::Fixed> f{};
  for (const PointInfo& p : kPoints) f.points.at(p.id) = to_fixed(g.points.at(p.id));
  f.spin_axis = to_fixed(g.spin_axis);
  f.wheel_radius = to_fixed(g.wheel_radius);
  f.static_toe_deg = to_fixed(g.static_toe_deg);
  f.rack_axis = to_fixed(g.rack_axis);
  f.has_track = g.has_track;
  f.track = to_fixed(g.track);
  f.has_damper = g.has_damper;
  f.damper_carrier = g.damper_carrier;
  return f;
}

namespace {

Optional2<double> optional_to_double(const Optional2<fixed::Fixed>& o) {
  return {o.present, to_double(o.a), to_double(o.b)};
}

ArmAngles<double> angles_to_double(const ArmAngles<fixed::Fixed>& a) {
  return {to_double(a.swing_deg), to_double(a.pitch_deg), to_double(a.yaw_deg)};
}

}  // namespace

Characteristics<double> to_double(const Characteristics<fixed::Fixed>& c) {
  const Alignment<double> alignment = {
      to_double(c.camber_deg), to_double(c.toe_deg),      to_double(c.caster_deg),
      to_double(c.kpi_deg),    to_double(c.steer_deg),    to_double(c.scrub_mm),
      to_double(c.trail_mm),   to_double(c.wheel_centre), to_double(c.contact_point)};
  return {alignment,
          to_double(c.ubj),
          to_double(c.lbj),
          to_double(c.tro),
          optional_to_double(c.front_view_ic),
          optional_to_double(c.roll_centre),
          optional_to_double(c.side_view_ic),
          optional_to_double(c.front_view_parallel),
          optional_to_double(c.side_view_parallel),
          angles_to_double(c.upper),
          angles_to_double(c.lower),
          optional_to_double(c.motion_ratio),
          to_double(c.residual_mm),
          to_double(c.scrub_heading_mm),
          to_double(c.trail_heading_mm)};
}

}  // namespace kingpin::host
