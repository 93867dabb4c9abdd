// The module's answers to valid RideHeight_xx frames: exactly Alignment_xx
// and SteeringAxis_xx at once, E2E-protected, with the double engine's exact
// values for that travel and rack (within DBC resolution + table error);
// right corners see the rack mirrored, rear corners ignore it, and travel or
// rack outside the tables' domain gives the edge's values, Valid, Clamped.
#include <stdint.h>

#include <cmath>
#include <string>
#include <vector>

#include "can/messages.hpp"
#include "fixed/fixed.hpp"
#include "support/fake_bus.hpp"
#include "support/fixed_helpers.hpp"
#include "tables/corner_tables.hpp"

#include "CppUTest/TestHarness.h"

using fake_bus::AlignmentMsg;
using fake_bus::Rig;
using fake_bus::SteeringMsg;
using kingpin::can::CanFrame;
using kingpin::can::Corner;

namespace {

// DBC resolution (half a step) + table error.
constexpr double kAngleTol = 0.006;  // camber, caster, KPI (deg)
constexpr double kToeTol = 0.007;    // deg
constexpr double kLengthTol = 0.06;  // scrub, trail (mm)

struct Answer {
  AlignmentMsg a;
  SteeringMsg s;
};

// The frames the last call to on_frame() produced: exactly the corner's
// Alignment and SteeringAxis, in either order, both E2E-valid.
Answer take_answer(Rig& rig, size_t before, Corner c) {
  const std::vector<CanFrame>& f = rig.sink.frames;
  LONGS_EQUAL(before + 2, f.size());
  const CanFrame* al = nullptr;
  const CanFrame* st = nullptr;
  for (size_t i = before; i < f.size(); ++i) {
    LONGS_EQUAL(8, f[i].dlc);
    CHECK_TEXT(fake_bus::ref_e2e_ok(f[i]), "output CRC");
    if (f[i].id == fake_bus::id_of(fake_bus::kAlignment, c)) al = &f[i];
    if (f[i].id == fake_bus::id_of(fake_bus::kSteering, c)) st = &f[i];
  }
  CHECK_TEXT(al != nullptr, "no Alignment frame of the corner");
  CHECK_TEXT(st != nullptr, "no SteeringAxis frame of the corner");
  return {fake_bus::decode_alignment(*al), fake_bus::decode_steering(*st)};
}

// Rack (when given) then the corner's ride height, at the same instant.
Answer ask(Rig& rig, Corner c, double travel, double rack) {
  rig.rack(rack);
  const size_t before = rig.sink.frames.size();
  rig.travel(c, travel);
  return take_answer(rig, before, c);
}

Answer ask_no_rack(Rig& rig, Corner c, double travel) {
  const size_t before = rig.sink.frames.size();
  rig.travel(c, travel);
  return take_answer(rig, before, c);
}

void check_near(double want, double got, double tol, const std::string& what) {
  if (!(std::fabs(want - got) <= tol))
    FAIL((what + ": expected " + std::to_string(want) + ", got " + std::to_string(got)).c_str());
}

void check_exact(const Answer& x, const fake_bus::Exact& e, const std::string& at) {
  check_near(e.camber_deg, x.a.camber_deg, kAngleTol, "camber " + at);
  check_near(e.toe_deg, x.a.toe_deg, kToeTol, "toe " + at);
  check_near(e.caster_deg, x.a.caster_deg, kAngleTol, "caster " + at);
  check_near(e.kpi_deg, x.s.kpi_deg, kAngleTol, "KPI " + at);
  check_near(e.scrub_mm, x.s.scrub_mm, kLengthTol, "scrub " + at);
  check_near(e.trail_mm, x.s.trail_mm, kLengthTol, "trail " + at);
}

void check_same_values(const Answer& x, const Answer& y, const std::string& at) {
  LONGS_EQUAL_TEXT(x.a.camber_raw, y.a.camber_raw, at.c_str());
  LONGS_EQUAL_TEXT(x.a.toe_raw, y.a.toe_raw, at.c_str());
  LONGS_EQUAL_TEXT(x.a.caster_raw, y.a.caster_raw, at.c_str());
  LONGS_EQUAL_TEXT(x.s.kpi_raw, y.s.kpi_raw, at.c_str());
  LONGS_EQUAL_TEXT(x.s.scrub_raw, y.s.scrub_raw, at.c_str());
  LONGS_EQUAL_TEXT(x.s.trail_raw, y.s.trail_raw, at.c_str());
}

void check_flags(const Answer& x, bool valid, bool fault, bool clamped, bool stale,
                 const std::string& at) {
  CHECK_TEXT(x.a.valid == valid, ("Valid " + at).c_str());
  CHECK_TEXT(x.s.valid == valid, ("SteeringAxis Valid " + at).c_str());
  CHECK_TEXT(x.a.sensor_fault == fault, ("SensorFault " + at).c_str());
  CHECK_TEXT(x.a.clamped == clamped, ("Clamped " + at).c_str());
  CHECK_TEXT(x.a.rack_stale == stale, ("RackStale " + at).c_str());
}

// round(value / (num / den)) for a Q39.24 value, ties away from zero.
int32_t to_steps(kingpin::fixed::Fixed v, int64_t num, int64_t den) {
  const fixed_helpers::Int128 n = static_cast<fixed_helpers::Int128>(v.raw()) * den;
  const fixed_helpers::Int128 d = static_cast<fixed_helpers::Int128>(num)
                                  << kingpin::fixed::Fixed::kFractionBits;
  const fixed_helpers::Int128 a = n < 0 ? -n : n;
  const fixed_helpers::Int128 q = (2 * a + d) / (2 * d);
  return static_cast<int32_t>(n < 0 ? -q : q);
}

// raw x 0.01 to the nearest Q39.24, ties away from zero.
kingpin::fixed::Fixed from_centi(int32_t raw) {
  const int64_t n = int64_t{raw} * kingpin::fixed::Fixed::kOne;
  const int64_t a = n < 0 ? -n : n;
  const int64_t q = (2 * a + 100) / 200;
  return kingpin::fixed::Fixed::from_raw(n < 0 ? -q : q);
}

// The module only carries the tables' estimate at the frame's travel (raw x
// 0.01 mm) and rack to the bus, rounded to the DBC resolution.
void check_carries_estimate(const Answer& x, const kingpin::tables::CornerTables& t,
                            int32_t travel_raw, int32_t rack_raw, const std::string& what) {
  const kingpin::fixed::Fixed travel = from_centi(travel_raw);
  const kingpin::fixed::Fixed rack = from_centi(rack_raw);
  const kingpin::tables::Estimate e = kingpin::tables::estimate(t, travel, rack);
  using kingpin::tables::index_of;
  using kingpin::tables::Quantity;
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::camber)], 1, 1000), x.a.camber_raw,
                   what.c_str());
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::toe)], 2, 1000), x.a.toe_raw, what.c_str());
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::caster)], 1, 1000), x.a.caster_raw,
                   what.c_str());
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::kpi)], 1, 1000), x.s.kpi_raw, what.c_str());
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::scrub)], 1, 100), x.s.scrub_raw,
                   what.c_str());
  LONGS_EQUAL_TEXT(to_steps(e.value[index_of(Quantity::trail)], 1, 100), x.s.trail_raw,
                   what.c_str());
  CHECK_TEXT(x.a.clamped == (e.travel_clamped || e.rack_clamped), what.c_str());
}

std::string at(double travel, double rack) {
  return "at travel " + std::to_string(travel) + " rack " + std::to_string(rack);
}

}  // namespace

TEST_GROUP(ModuleValues) {
  Rig rig;
  void setup() override { rig.configure_all(); }
};

TEST(ModuleValues, ValidRideHeightIsAnsweredAtOnceWithExactlyTwoFrames) {
  rig.rack(0.0);
  CHECK(rig.sink.frames.empty());  // the rack alone is not answered
  const size_t before = rig.sink.frames.size();
  rig.travel(Corner::fl, 10.0);
  LONGS_EQUAL(2, rig.sink.frames.size() - before);
  const Answer x = take_answer(rig, before, Corner::fl);
  check_flags(x, true, false, false, false, "FL");
  // Same for every corner, with its own IDs.
  const Corner corners[] = {Corner::fr, Corner::rl, Corner::rr};
  for (Corner c : corners) {
    const size_t b = rig.sink.frames.size();
    rig.travel(c, -5.0);
    const Answer y = take_answer(rig, b, c);
    check_flags(y, true, false, false, false, "corner");
  }
}

TEST(ModuleValues, OutputCountersCountPerMessage) {
  std::vector<uint8_t> al, st;
  for (int n = 0; n < 40; ++n) {
    const Answer x = ask(rig, Corner::fl, -20.0 + n, 1.0);
    al.push_back(x.a.counter);
    st.push_back(x.s.counter);
    ask_no_rack(rig, Corner::rl, 3.0);  // another corner's messages count apart
  }
  for (size_t i = 1; i < al.size(); ++i) {
    LONGS_EQUAL((al[i - 1] + 1) % 16, al[i]);
    LONGS_EQUAL((st[i - 1] + 1) % 16, st[i]);
  }
  const std::vector<CanFrame> rl = rig.sink.with_id(0x222);
  LONGS_EQUAL(40, rl.size());
  for (size_t i = 1; i < rl.size(); ++i)
    LONGS_EQUAL((fake_bus::ref_counter(rl[i - 1]) + 1) % 16, fake_bus::ref_counter(rl[i]));
}

TEST(ModuleValues, FrontLeftMatchesTheDoubleEngine) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  const double travels[] = {-60.0, -55.55, -31.0, -12.34, 0.0, 0.01,
                            7.77,  25.0,   48.91, 59.99,  60.0};
  const double racks[] = {-20.0, -13.57, -5.0, 0.0, 2.46, 11.11, 19.99, 20.0};
  for (double t : travels) {
    for (double r : racks) {
      const Answer x = ask(rig, Corner::fl, t, r);
      check_flags(x, true, false, false, false, at(t, r));
      check_exact(x, fake_bus::exact(s.front_linkage, t, r), "FL " + at(t, r));
    }
  }
}

// Exactly the tables' estimate at the frame's values, every 0.01 mm counts.
TEST(ModuleValues, CarriesTheTablesEstimateExactly) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  fixed_helpers::Rng rng(4321);
  for (int n = 0; n < 500; ++n) {
    const int32_t travel = static_cast<int32_t>(rng.next() % 16001u) - 8000;  // +-80 mm
    const int32_t rack = static_cast<int32_t>(rng.next() % 5001u) - 2500;     // +-25 mm
    rig.sensor(fake_bus::kRack, rack);
    const Corner c = static_cast<Corner>(rng.next() % 4u);
    const size_t before = rig.sink.frames.size();
    rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, c), travel);
    const Answer x = take_answer(rig, before, c);
    const bool front = c == Corner::fl || c == Corner::fr;
    const int32_t seen_rack = c == Corner::fr ? -rack : rack;
    check_carries_estimate(
        x, front ? s.front : s.rear, travel, front ? seen_rack : 0,
        "corner " + std::to_string(static_cast<int>(c)) + " " + at(travel / 100.0, rack / 100.0));
  }
}

// The right corner is the left one mirrored: at rack r it is the left-hand
// geometry at -r (rack +X moves the right tie-rod inner inboard).
TEST(ModuleValues, FrontRightSeesTheMirroredRack) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  const double travels[] = {-40.0, 0.0, 22.22};
  const double racks[] = {-18.0, -6.5, 0.0, 3.33, 15.0};
  for (double t : travels) {
    for (double r : racks) {
      const Answer fr = ask(rig, Corner::fr, t, r);
      const Answer fl = ask(rig, Corner::fl, t, -r);
      check_flags(fr, true, false, false, false, "FR " + at(t, r));
      check_same_values(fl, fr, "FR at r vs FL at -r, " + at(t, r));
      check_exact(fr, fake_bus::exact(s.front_linkage, t, -r), "FR " + at(t, r));
    }
  }
  // Rack toward the left: the left tie-rod inner moves outboard (toe out on
  // this front-steer corner), the right one inboard (toe in): both wheels
  // point the same way.
  const Answer fl = ask(rig, Corner::fl, 0.0, 10.0);
  const Answer fr = ask(rig, Corner::fr, 0.0, 10.0);
  const Answer straight = ask(rig, Corner::fl, 0.0, 0.0);
  CHECK(fl.a.toe_deg < straight.a.toe_deg - 1.0);
  CHECK(fr.a.toe_deg > straight.a.toe_deg + 1.0);
}

TEST(ModuleValues, RearCornersIgnoreTheRack) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  const double travels[] = {-60.0, -33.3, 0.0, 14.14, 59.0};
  for (double t : travels) {
    // No rack ever: still valid, not stale.
    const Answer none = ask_no_rack(rig, Corner::rl, t);
    check_flags(none, true, false, false, false, "RL no rack " + at(t, 0));
    check_exact(none, fake_bus::exact(s.rear_linkage, t, 0.0), "RL " + at(t, 0));
    const Answer rr = ask_no_rack(rig, Corner::rr, t);
    check_same_values(none, rr, "RR vs RL " + at(t, 0));
    check_flags(rr, true, false, false, false, "RR no rack");
  }
  const double racks[] = {-19.0, 0.0, 7.0, 30.0};
  for (double r : racks) {
    const Answer rl = ask(rig, Corner::rl, 12.0, r);
    const Answer rr = ask(rig, Corner::rr, 12.0, r);
    check_flags(rl, true, false, false, false, "RL " + at(12, r));
    check_flags(rr, true, false, false, false, "RR " + at(12, r));
    check_same_values(ask_no_rack(rig, Corner::rl, 12.0), rl, "RL rack independent");
    check_same_values(rl, rr, "RR vs RL");
  }
  // A stale rack does not matter either.
  rig.clock.advance_ms(500);
  rig.module.tick();
  const Answer late = ask_no_rack(rig, Corner::rl, 12.0);
  check_flags(late, true, false, false, false, "RL with a stale rack");
}

TEST(ModuleValues, TravelOutsideTheDomainGivesTheEdge) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  const Answer edge_hi = ask(rig, Corner::fl, s.travel_max, 4.0);
  check_flags(edge_hi, true, false, false, false, "at the upper edge (inside)");
  const Answer above = ask(rig, Corner::fl, s.travel_max + 15.0, 4.0);
  check_flags(above, true, false, true, false, "above the domain");
  check_same_values(edge_hi, above, "above the domain");
  check_exact(above, fake_bus::exact(s.front_linkage, s.travel_max, 4.0), "edge");

  const Answer edge_lo = ask(rig, Corner::fl, s.travel_min, -4.0);
  const Answer below = ask(rig, Corner::fl, s.travel_min - 200.0, -4.0);
  check_flags(edge_lo, true, false, false, false, "at the lower edge");
  check_flags(below, true, false, true, false, "below the domain");
  check_same_values(edge_lo, below, "below the domain");

  // Rear: the same with its own domain.
  const Answer rear_edge = ask_no_rack(rig, Corner::rr, s.rear_travel_max);
  const Answer rear_above = ask_no_rack(rig, Corner::rr, 300.0);
  check_flags(rear_edge, true, false, false, false, "rear edge");
  check_flags(rear_above, true, false, true, false, "rear above");
  check_same_values(rear_edge, rear_above, "rear above");
  // Extreme raw travel values (not 0x8000): still the edge, still valid.
  const Answer far = ask(rig, Corner::fl, 327.67, 0.0);
  const Answer far_low = ask(rig, Corner::fl, -327.67, 0.0);
  check_flags(far, true, false, true, false, "327.67 mm");
  check_flags(far_low, true, false, true, false, "-327.67 mm");
  check_same_values(ask(rig, Corner::fl, s.travel_max, 0.0), far, "327.67 mm");
  check_same_values(ask(rig, Corner::fl, s.travel_min, 0.0), far_low, "-327.67 mm");
}

TEST(ModuleValues, RackOutsideTheDomainGivesTheEdge) {
  const fake_bus::FsSetup& s = fake_bus::fs_setup();
  const Answer edge = ask(rig, Corner::fl, 10.0, s.rack_max);
  check_flags(edge, true, false, false, false, "rack at the edge");
  const Answer beyond = ask(rig, Corner::fl, 10.0, s.rack_max + 5.0);
  check_flags(beyond, true, false, true, false, "rack beyond");
  check_same_values(edge, beyond, "rack beyond");
  check_exact(beyond, fake_bus::exact(s.front_linkage, 10.0, s.rack_max), "rack edge");
  const Answer low = ask(rig, Corner::fl, 10.0, -300.0);
  check_flags(low, true, false, true, false, "rack far below");
  check_same_values(ask(rig, Corner::fl, 10.0, s.rack_min), low, "rack far below");
  // FR at -25 sees +25: beyond its upper edge.
  const Answer fr = ask(rig, Corner::fr, 10.0, -(s.rack_max + 5.0));
  check_flags(fr, true, false, true, false, "FR mirrored rack beyond");
  check_same_values(edge, fr, "FR mirrored rack beyond");
  // Both travel and rack outside: the corner of the domain.
  const Answer both = ask(rig, Corner::fl, 100.0, -100.0);
  check_flags(both, true, false, true, false, "both outside");
  check_same_values(ask(rig, Corner::fl, s.travel_max, s.rack_min), both, "both outside");
}
