// On-target instruction counts and stack depths of the core on QEMU's
// mps2-an385 (Cortex-M3), run with `-icount shift=0`: one instruction per
// virtual nanosecond, so SysTick on the 25 MHz processor clock ticks once
// per 40 instructions, repeatably whatever the host's load. A loop of known
// length checks that ratio first. Run by scripts/target-report, which
// records the figures in docs/PERFORMANCE.md's format.
#include <stdint.h>

#include "board.hpp"
#include "can/messages.hpp"
#include "default_geometry.hpp"
#include "hal/static_memory_bus.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "lock25_geometry.hpp"
#include "module/configure.hpp"
#include "module/module.hpp"
#include "tables/build_tables.hpp"
#include "tables/corner_tables.hpp"
#include "text_line.hpp"

namespace {

using kingpin::fixed::Fixed;
using F = Fixed;
namespace board = kingpin::board;

// Instructions from processor-clock ticks (exact to one tick, 40 instructions).
uint64_t instructions_since(uint64_t start_ticks) {
  return (board::ticks() - start_ticks) * board::kInstructionsPerTick;
}

// "name value" on one line, the format scripts/target-report reads.
void report(const char* name, uint64_t value) {
  target_text::Line(board::write_stdout_line) << name << " " << value;
}

kingpin::tables::CornerTables g_tables;
kingpin::tables::CornerTables g_damper_tables;  // the same corner, its damper as the travel sensor
volatile int64_t g_sink;                        // keeps the breakdown's results alive

struct NullSink final : kingpin::module::FrameSink {
  bool send(const kingpin::can::CanFrame&) override { return true; }
};

// subs + bne: two instructions per iteration.
uint64_t calibration_instructions_per_tick() {
  constexpr uint32_t kLoop = 1000000;
  uint32_t n = kLoop;
  const uint64_t t0 = board::ticks();
  __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
  return 2ull * kLoop / (board::ticks() - t0);
}

// Where a table build's instructions go: the arithmetic it is made of and
// the pieces of one node (a node = one chord-Newton solve from the
// extrapolated pose + one alignment). Per-call averages; the operand mix
// of the arithmetic is the solver's (millimetre-sized and unit-sized
// values), read through volatiles so nothing folds away.
void breakdown(const kingpin::Linkage<F>& k) {
  static volatile int64_t in[16];
  const int64_t vals[16] = {123456789,  -98765432,     5000000000LL,  -7696581394432LL, 16777216,
                            2000000000, -3000000000LL, 11111111111LL, 8388608,          -1,
                            77777777,   4444444444LL,  -555555555,    999999999999LL,   3,
                            -16777216};
  for (int i = 0; i < 16; ++i) in[i] = vals[i];
  constexpr uint32_t kN = 1000;
  auto a = [](uint32_t i) { return F::from_raw(in[i & 15]); };
  auto b = [](uint32_t i) { return F::from_raw(in[(i + 5) & 15]); };
  uint64_t t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = in[i & 15] + in[(i + 5) & 15];
  const uint64_t loop = instructions_since(t0) / kN;  // the loop and its volatile reads
  auto per_call = [&](const char* label, uint64_t start) {
    const uint64_t total = instructions_since(start) / kN;
    report(label, total > loop ? total - loop : 0);
  };
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) * b(i)).raw();
  per_call("per_call_mul", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i)
    g_sink = (F::from_raw(in[i & 15] >> 8) * F::from_raw(in[(i + 5) & 15] >> 8)).raw();
  per_call("per_call_mul_below_256", t0);  // both magnitudes below 2^32 raw: one 32x32 product
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) - b(i)).raw();
  per_call("per_call_sub", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) / b(i)).raw();
  per_call("per_call_div", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = half(a(i)).raw();
  per_call("per_call_half", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = kingpin::fixed::sqrt(a(i)).raw();
  per_call("per_call_sqrt", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = kingpin::fixed::atan2_deg(a(i), b(i)).raw();
  per_call("per_call_atan2", t0);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kN; ++i)
    g_sink = kingpin::fixed::asin_deg(F::from_raw(in[i & 15] >> 20)).raw();
  per_call("per_call_asin", t0);

  // The pieces of a node, at a pose solved at travel 20, rack 5, the next
  // node 2.5 mm of rack away; each repeated kM times.
  kingpin::Pose<F> p = kingpin::design_pose(k);
  kingpin::march(k, p, {F(), F()}, {F::from_int(20), F::from_int(5)});
  const kingpin::Target<F> t = {F::from_int(20), F::from_ratio(15, 2)};
  constexpr uint32_t kM = 20;
  F r[kingpin::kUnknowns] = {};
  F dx[kingpin::kUnknowns] = {};
  kingpin::LuFactors<F, kingpin::kUnknowns> f = {};
  t0 = board::ticks();
  for (uint32_t i = 0; i < kM; ++i) kingpin::residuals(k, p, t, r);
  report("per_call_residuals", instructions_since(t0) / kM);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kM; ++i) kingpin::jacobian(k, p, t.rack, f.lu);
  report("per_call_jacobian", instructions_since(t0) / kM);
  uint64_t factor = 0, solve = 0;
  for (uint32_t i = 0; i < kM; ++i) {
    kingpin::jacobian(k, p, t.rack, f.lu);
    kingpin::residuals(k, p, t, r);
    t0 = board::ticks();
    kingpin::lu_factor(f);
    factor += instructions_since(t0);
    t0 = board::ticks();
    kingpin::lu_solve(f, r, dx);
    solve += instructions_since(t0);
  }
  report("per_call_lu_factor", factor / kM);
  report("per_call_lu_solve", solve / kM);
  t0 = board::ticks();
  for (uint32_t i = 0; i < kM; ++i) g_sink = kingpin::alignment(k, p).toe_deg.raw();
  report("per_call_alignment", instructions_since(t0) / kM);
  // One node as the build solves it: from the pose extrapolated (linearly)
  // from two nodes 2.5 mm apart.
  kingpin::Pose<F> prev = kingpin::design_pose(k);
  kingpin::march(k, prev, {F(), F()}, {F::from_int(20), F::from_ratio(5, 2)});
  kingpin::Pose<F> guess = p;
  kingpin::Vec3<F>* const g_pts[3] = {&guess.ubj, &guess.lbj, &guess.tro};
  const kingpin::Vec3<F>* const now_pts[3] = {&p.ubj, &p.lbj, &p.tro};
  const kingpin::Vec3<F>* const prev_pts[3] = {&prev.ubj, &prev.lbj, &prev.tro};
  for (int q = 0; q < 3; ++q) *g_pts[q] = *now_pts[q] + (*now_pts[q] - *prev_pts[q]);
  uint64_t node = 0;
  for (uint32_t i = 0; i < kM; ++i) {
    kingpin::Pose<F> pose = p;
    t0 = board::ticks();
    kingpin::tables::march_to_node(k, pose, guess, {F::from_int(20), F::from_int(5)}, t);
    node += instructions_since(t0);
  }
  report("per_node_solve", node / kM);
}

}  // namespace

int kingpin::board::image_main() {
  board::start_ticks();
  report("instructions_per_tick", calibration_instructions_per_tick());

  const kingpin::CornerGeometry<F> g = default_corner::geometry();
  board::paint_stack();
  uint64_t t0 = board::ticks();
  const kingpin::module::ConfigureResult r =
      kingpin::module::configure(g, default_corner::domain(), g_tables);
  const uint64_t build = instructions_since(t0);
  const size_t build_stack = board::stack_used();  // before report() uses the stack
  report("table_build_front_corner_instructions", build);
  report("table_build_stack_bytes", build_stack);
  if (r.status != kingpin::module::ConfigureStatus::ok) return 1;
  kingpin::tables::Domain damper_domain = default_corner::domain();
  damper_domain.input = kingpin::tables::TravelInput::damper;
  t0 = board::ticks();
  const kingpin::module::ConfigureResult rd =
      kingpin::module::configure(g, damper_domain, g_damper_tables);
  report("table_build_damper_corner_instructions", instructions_since(t0));
  if (rd.status != kingpin::module::ConfigureStatus::ok) return 1;
  // The test set's hardest corner, into the damper corner's storage (its
  // tables are built again below).
  t0 = board::ticks();
  const kingpin::module::ConfigureResult rl = kingpin::module::configure(
      lock25_corner::geometry(), lock25_corner::domain(), g_damper_tables);
  report("table_build_lock25_corner_instructions", instructions_since(t0));
  if (rl.status != kingpin::module::ConfigureStatus::ok) return 1;
  kingpin::module::configure(g, damper_domain, g_damper_tables);

  kingpin::Linkage<F> k = {};
  kingpin::make_linkage(g, k);
  {
    kingpin::Pose<F> p = kingpin::design_pose(k);
    t0 = board::ticks();
    kingpin::march(k, p, {F(), F()}, {F::from_int(2), F::from_int(1)});
    report("fixed_solve_warm_2mm_instructions", instructions_since(t0));
    kingpin::Pose<F> q = kingpin::design_pose(k);
    t0 = board::ticks();
    kingpin::march(k, q, {F(), F()}, {F::from_int(60), F::from_int(20)});
    report("fixed_solve_cold_60mm_20mm_instructions", instructions_since(t0));
  }
  breakdown(k);

  constexpr uint32_t kReps = 1000;
  volatile int64_t sink = 0;
  t0 = board::ticks();
  for (uint32_t i = 0; i < kReps; ++i) {
    const kingpin::tables::Estimate e = kingpin::tables::estimate(
        g_tables, F::from_raw(static_cast<int64_t>(i) * 1000003 - 500000000), F::from_raw(12345));
    sink = sink + e.value[0].raw();
  }
  report("table_estimate_instructions", instructions_since(t0) / kReps);

  // The real-time path: one RideHeight frame in, decoded, estimated, and
  // Alignment + SteeringAxis encoded and handed to the sink. The mean over
  // a steady stream, then the worst single frame over every branch the
  // path has: travel inside and beyond the domain on both sides, the rack
  // fresh and stale, alive-counter jumps, a sensor fault.
  NullSink bus;
  kingpin::hal::ManualClock clock;
  kingpin::module::Module m(bus, clock);
  m.set_corner(kingpin::can::Corner::fl, &g_tables);
  m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId, 500, 0, 0));
  kingpin::can::CanFrame frames[16];
  for (uint32_t i = 0; i < 16; ++i)
    frames[i] = kingpin::can::encode_sensor(kingpin::can::kRideHeightId,
                                            static_cast<int32_t>(i) * 300 - 2000, 0,
                                            static_cast<uint8_t>(i));
  board::paint_stack();
  t0 = board::ticks();
  for (uint32_t i = 0; i < kReps; ++i) m.on_frame(frames[i % 16]);
  const uint64_t mean = instructions_since(t0) / kReps;
  uint64_t worst = 0;
  uint8_t counter = 0;
  for (uint32_t i = 0; i < 64; ++i) {
    clock.set(uint64_t{i} * 10000u);
    if (i < 32 || i >= 48)  // the rack goes stale for frames 32..47
      m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId,
                                             static_cast<int32_t>(i % 8) * 700 - 2500, 0,
                                             static_cast<uint8_t>(i & 15u)));
    counter = static_cast<uint8_t>((counter + (i % 9 == 0 ? 3 : 1)) & 15u);  // some jumps
    const kingpin::can::CanFrame f = kingpin::can::encode_sensor(
        kingpin::can::kRideHeightId, static_cast<int32_t>(i) * 250 - 8000, i % 13 == 0 ? 1 : 0,
        counter);
    t0 = board::ticks();
    m.on_frame(f);
    const uint64_t one = instructions_since(t0);
    worst = one > worst ? one : worst;
  }
  // The same frames into a corner whose Travel is its damper's length
  // change: one more bicubic estimate (the damper table) per frame.
  m.set_corner(kingpin::can::Corner::fl, &g_damper_tables);
  uint64_t damper_worst = 0;
  for (uint32_t i = 0; i < 64; ++i) {
    clock.set(uint64_t{1000000} + uint64_t{i} * 10000u);
    if (i < 32 || i >= 48)
      m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId,
                                             static_cast<int32_t>(i % 8) * 700 - 2500, 0,
                                             static_cast<uint8_t>((i + 1) & 15u)));
    counter = static_cast<uint8_t>((counter + (i % 9 == 0 ? 3 : 1)) & 15u);
    const kingpin::can::CanFrame f = kingpin::can::encode_sensor(
        kingpin::can::kRideHeightId, static_cast<int32_t>(i) * 250 - 8000, i % 13 == 0 ? 1 : 0,
        counter);
    t0 = board::ticks();
    m.on_frame(f);
    const uint64_t one = instructions_since(t0);
    damper_worst = one > damper_worst ? one : damper_worst;
  }
  const size_t frame_stack = board::stack_used();
  // Camber to the road: a four-corner module with the car's geometry (FS
  // car-like: 1,200 / 1,160 mm tracks, 1,530 mm apart), the rear corners
  // damper sensors (the wheel travel from the damper table at the tick
  // too: the worst case). Every tick here sends the five road frames, each
  // tenth ModuleStatus too; the worst tick over a second of cycles.
  kingpin::module::VehicleGeometry car = {};
  for (int i = 0; i < 4; ++i)
    car.corner[i] = {i < 2 ? F() : F::from_int(-1530), F::from_int(i < 2 ? 600 : 580), F()};
  car.axle_spacing = F::from_int(1530);
  kingpin::module::Module road(bus, clock);
  road.set_corner(kingpin::can::Corner::fl, &g_tables);
  road.set_corner(kingpin::can::Corner::fr, &g_tables);
  road.set_corner(kingpin::can::Corner::rl, &g_damper_tables);
  road.set_corner(kingpin::can::Corner::rr, &g_damper_tables);
  road.set_vehicle(&car);
  uint64_t road_worst = 0;
  uint64_t road_sum = 0;
  for (uint32_t i = 0; i < 100; ++i) {
    clock.set(uint64_t{3000000} + uint64_t{i} * 10000u);
    const uint8_t c = static_cast<uint8_t>(i & 15u);
    road.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId,
                                              static_cast<int32_t>(i % 7) * 500 - 1500, 0, c));
    for (uint32_t k = 0; k < 4; ++k)
      road.on_frame(kingpin::can::encode_sensor(
          kingpin::can::kRideHeightId + k, static_cast<int32_t>((i * 37 + k * 911) % 9000) - 4500,
          0, c));
    t0 = board::ticks();
    road.tick();
    const uint64_t one = instructions_since(t0);
    road_sum += one;
    road_worst = one > road_worst ? one : road_worst;
  }
  report("road_tick_worst_instructions", road_worst);
  report("road_tick_mean_instructions", road_sum / 100);
  report("frame_to_two_frames_instructions", mean);
  report("frame_to_two_frames_worst_instructions", worst);
  report("frame_to_two_frames_damper_worst_instructions", damper_worst);
  report("frame_path_stack_bytes", frame_stack);
  return 0;
}
