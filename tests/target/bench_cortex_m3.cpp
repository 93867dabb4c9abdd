// On-target instruction counts of the core's real-time and configuration
// paths, on QEMU's Cortex-M3 with -icount shift=0 (one instruction per
// virtual nanosecond). SysTick on its reference clock then ticks once per
// fixed number of instructions, which a loop of known length calibrates.
// Run by bench/target_instructions.sh; figures go to docs/PERFORMANCE.md.
#include <stdint.h>

#include "can/messages.hpp"
#include "fixed/fixed_math.hpp"
#include "golden.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "module/configure.hpp"
#include "module/module.hpp"
#include "tables/build_tables.hpp"
#include "tables/corner_tables.hpp"

namespace {

using kingpin::fixed::Fixed;
using F = Fixed;

volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }
uint32_t ticks() { return reg(0xE000E018); }  // SysTick CVR counts down
uint32_t elapsed(uint32_t start) { return (start - ticks()) & 0xFFFFFFu; }

void print(const char* label, uint64_t value) {
  char out[96];
  unsigned n = 0;
  while (*label != '\0' && n < 60) out[n++] = *label++;
  out[n++] = ' ';
  char digits[24];
  int k = 0;
  do {
    digits[k++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (k > 0) out[n++] = digits[--k];
  out[n] = '\0';
  golden::print_line(out);
}

kingpin::tables::CornerTables g_tables;
volatile int64_t g_sink;  // keeps the breakdown's results alive

struct NullBus : kingpin::module::FrameSink, kingpin::module::Clock {
  bool send(const kingpin::can::CanFrame&) override { return true; }
  uint64_t now_us() const override { return now; }
  uint64_t now = 0;
};

// Where a table build's instructions go: the arithmetic it is made of and
// the pieces of one node (a node = one chord-Newton solve from the
// extrapolated pose + one alignment). Per-call averages; the operand mix
// of the arithmetic is the solver's (millimetre-sized and unit-sized
// values), read through volatiles so nothing folds away.
template <typename Count>
void breakdown(const kingpin::Linkage<F>& k, Count instructions) {
  static volatile int64_t in[16];
  const int64_t vals[16] = {123456789,      -98765432,  5000000000LL,    -7696581394432LL,
                            16777216,       2000000000, -3000000000LL,   11111111111LL,
                            8388608,        -1,         77777777,        4444444444LL,
                            -555555555,     999999999999LL, 3,           -16777216};
  for (int i = 0; i < 16; ++i) in[i] = vals[i];
  constexpr uint32_t kN = 1000;
  auto a = [](uint32_t i) { return F::from_raw(in[i & 15]); };
  auto b = [](uint32_t i) { return F::from_raw(in[(i + 5) & 15]); };
  uint32_t t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = in[i & 15] + in[(i + 5) & 15];
  const uint64_t loop = instructions(t0, kN);  // the loop and its volatile reads
  auto per_call = [&](const char* label, uint32_t start) {
    print(label, instructions(start, kN) - loop);
  };
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) * b(i)).raw();
  per_call("per_call_mul", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (F::from_raw(in[i & 15] >> 8) * F::from_raw(in[(i + 5) & 15] >> 8)).raw();
  per_call("per_call_mul_below_256", t0);  // both magnitudes below 2^32 raw: one 32x32 product
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) - b(i)).raw();
  per_call("per_call_sub", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = (a(i) / b(i)).raw();
  per_call("per_call_div", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = half(a(i)).raw();
  per_call("per_call_half", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = kingpin::fixed::sqrt(a(i)).raw();
  per_call("per_call_sqrt", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = kingpin::fixed::atan2_deg(a(i), b(i)).raw();
  per_call("per_call_atan2", t0);
  t0 = ticks();
  for (uint32_t i = 0; i < kN; ++i) g_sink = kingpin::fixed::asin_deg(F::from_raw(in[i & 15] >> 20)).raw();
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
  t0 = ticks();
  for (uint32_t i = 0; i < kM; ++i) kingpin::residuals(k, p, t, r);
  print("per_call_residuals", instructions(t0, kM));
  t0 = ticks();
  for (uint32_t i = 0; i < kM; ++i) kingpin::jacobian(k, p, t.rack, f.lu);
  print("per_call_jacobian", instructions(t0, kM));
  uint64_t factor = 0, solve = 0;
  for (uint32_t i = 0; i < kM; ++i) {
    kingpin::jacobian(k, p, t.rack, f.lu);
    kingpin::residuals(k, p, t, r);
    t0 = ticks();
    kingpin::lu_factor(f);
    factor += instructions(t0, 1);
    t0 = ticks();
    kingpin::lu_solve(f, r, dx);
    solve += instructions(t0, 1);
  }
  print("per_call_lu_factor", factor / kM);
  print("per_call_lu_solve", solve / kM);
  t0 = ticks();
  for (uint32_t i = 0; i < kM; ++i) g_sink = kingpin::alignment(k, p).toe_deg.raw();
  print("per_call_alignment", instructions(t0, kM));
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
    t0 = ticks();
    kingpin::tables::march_to_node(k, pose, guess, {F::from_int(20), F::from_int(5)}, t);
    node += instructions(t0, 1);
  }
  print("per_node_solve", node / kM);
}

}  // namespace

int golden::run() {
  reg(0xE000E014) = 0xFFFFFF;  // reload
  reg(0xE000E018) = 0;
  reg(0xE000E010) = 1;  // enable, reference clock
  // Calibrate: 2 instructions per iteration (subs, bne).
  constexpr uint32_t kLoop = 1000000;
  uint32_t n = kLoop;
  uint32_t t0 = ticks();
  __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
  const uint64_t per_tick_x1000 = 2ull * kLoop * 1000 / elapsed(t0);
  print("instructions_per_tick_x1000", per_tick_x1000);
  auto instructions = [&](uint32_t start, uint32_t reps) {
    return static_cast<uint64_t>(elapsed(start)) * per_tick_x1000 / 1000 / reps;
  };

  const kingpin::CornerGeometry<F> g = fs_front_geometry();
  const kingpin::tables::Domain d = {F::from_int(-60), F::from_int(60), F::from_int(-20),
                                     F::from_int(20), true};
  t0 = ticks();
  kingpin::module::configure(g, d, g_tables);
  print("table_build", instructions(t0, 1));

  kingpin::Linkage<F> k = {};
  kingpin::make_linkage(g, k);
  {
    kingpin::Pose<F> p = kingpin::design_pose(k);
    t0 = ticks();
    kingpin::march(k, p, {F(), F()}, {F::from_int(2), F::from_int(1)});
    print("fixed_solve_warm_2mm", instructions(t0, 1));
    kingpin::Pose<F> q = kingpin::design_pose(k);
    t0 = ticks();
    kingpin::march(k, q, {F(), F()}, {F::from_int(60), F::from_int(20)});
    print("fixed_solve_cold_60mm_20mm", instructions(t0, 1));
  }

  breakdown(k, instructions);

  constexpr uint32_t kReps = 1000;
  volatile int32_t sink = 0;
  t0 = ticks();
  for (uint32_t i = 0; i < kReps; ++i) {
    const kingpin::tables::Estimate e = kingpin::tables::estimate(
        g_tables, F::from_raw(static_cast<int64_t>(i) * 1000003 - 500000000), F::from_raw(12345));
    sink = sink + static_cast<int32_t>(e.value[0].raw());
  }
  print("table_estimate", instructions(t0, kReps));

  NullBus bus;
  kingpin::module::Module m(bus, bus);
  m.set_corner(kingpin::can::Corner::FL, &g_tables);
  m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId, 500, 0, 0));
  kingpin::can::CanFrame frames[16];
  for (uint32_t i = 0; i < 16; ++i)
    frames[i] = kingpin::can::encode_sensor(kingpin::can::kRideHeightId,
                                            static_cast<int32_t>(i) * 300 - 2000, 0,
                                            static_cast<uint8_t>(i));
  t0 = ticks();
  for (uint32_t i = 0; i < kReps; ++i) m.on_frame(frames[i % 16]);
  print("module_ride_height_frame_to_two_frames_out", instructions(t0, kReps));
  return 0;
}
