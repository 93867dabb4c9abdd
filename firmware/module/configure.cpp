#include "module/configure.hpp"

#include "fixed/fixed_math.hpp"
#include "kinematics/make_linkage.hpp"

namespace kingpin::module {
namespace {

uint16_t crc16_byte(uint16_t crc16, uint8_t byte) {
  unsigned crc = crc16 ^ (unsigned{byte} << 8);
  for (int bit = 0; bit < 8; ++bit)
    crc = ((crc & 0x8000u) != 0 ? (crc << 1) ^ 0x1021u : crc << 1) & 0xFFFFu;
  return static_cast<uint16_t>(crc);
}

uint16_t crc16_word(uint16_t crc, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) crc = crc16_byte(crc, static_cast<uint8_t>(v >> (8 * i)));
  return crc;
}

}  // namespace

ConfigureResult configure(const CornerGeometry<fixed::Fixed>& geometry,
                          const tables::Domain& domain, tables::CornerTables& out) {
  ConfigureResult r = {};
  Linkage<fixed::Fixed> linkage = {};
  r.geometry = make_linkage(geometry, linkage);
  if (r.geometry.fault != GeometryFault::none) {
    r.status = ConfigureStatus::bad_geometry;
    return r;
  }
  r.build = tables::build_tables(linkage, domain, out);
  switch (r.build.status) {
    case tables::BuildStatus::ok:
      r.status = ConfigureStatus::ok;
      break;
    case tables::BuildStatus::bad_domain:
      r.status = ConfigureStatus::bad_domain;
      break;
    case tables::BuildStatus::unreachable:
      r.status = ConfigureStatus::unreachable;
      break;
    case tables::BuildStatus::out_of_range:
      r.status = ConfigureStatus::out_of_range;
      break;
    case tables::BuildStatus::over_budget:
      r.status = ConfigureStatus::over_budget;
      break;
    case tables::BuildStatus::damper_not_monotonic:
      r.status = ConfigureStatus::damper_not_monotonic;
      break;
    case tables::BuildStatus::no_damper:
      r.status = ConfigureStatus::no_damper;
      break;
  }
  return r;
}

uint16_t tables_id(const tables::CornerTables& t, uint16_t crc) {
  const tables::Domain& d = t.domain;
  const fixed::Fixed bounds[4] = {d.travel_min, d.travel_max, d.rack_min, d.rack_max};
  for (const fixed::Fixed& v : bounds) crc = crc16_word(crc, static_cast<uint64_t>(v.raw()), 8);
  crc = crc16_byte(crc, d.steered ? 1 : 0);
  if (d.input ==
      tables::TravelInput::damper) {  // (nothing more for a wheel-travel sensor: ids unchanged)
    crc = crc16_byte(crc, 2);
    const fixed::Fixed span[2] = {t.damper.length_min, t.damper.length_max};
    for (const fixed::Fixed& v : span) crc = crc16_word(crc, static_cast<uint64_t>(v.raw()), 8);
    for (int j = 0; j < tables::kDamperRackCoefficients; ++j)
      for (int i = 0; i < tables::kDamperCoefficients; ++i)
        crc = crc16_word(crc, static_cast<uint32_t>(t.damper.coefficients[j][i]), 4);
  }
  for (int q = 0; q < tables::kQuantities; ++q)
    for (int j = 0; j < tables::kRackCoefficients; ++j)
      for (int i = 0; i < tables::kTravelCoefficients; ++i)
        crc = crc16_word(crc, static_cast<uint32_t>(t.coefficients[q][j][i]), 4);
  return crc;
}

uint16_t vehicle_id(const VehicleGeometry& v, uint16_t crc) {
  crc = crc16_byte(crc, 3);  // after the corners' tables: a car, not a fifth corner
  for (const VehicleCorner& c : v.corner) {
    const fixed::Fixed place[3] = {c.forward, c.lateral, c.ground_offset};
    for (const fixed::Fixed& x : place) crc = crc16_word(crc, static_cast<uint64_t>(x.raw()), 8);
  }
  return crc16_word(crc, static_cast<uint64_t>(v.axle_spacing.raw()), 8);
}

}  // namespace kingpin::module
