// On-target instruction counts and stack depths of the core on QEMU's
// mps2-an385 (Cortex-M3), run with `-icount shift=0`: one instruction per
// virtual nanosecond, so SysTick on the 25 MHz processor clock ticks once
// per 40 instructions, repeatably whatever the host's load. A loop of known
// length checks that ratio first. Run by scripts/target-report, which
// records the figures in docs/PERFORMANCE.md's format.
#include <stdint.h>
#include <string.h>

#include "board.hpp"
#include "can/messages.hpp"
#include "default_geometry.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "module/configure.hpp"
#include "module/module.hpp"
#include "static_memory_bus.hpp"
#include "tables/corner_tables.hpp"
#include "text_line.hpp"

namespace {

using kingpin::fixed::Fixed;
using F = Fixed;
namespace board = kingpin::board;

void print(const char* text) {
  board::write_stdout(text, strlen(text));
  board::write_stdout("\n", 1);
}

// Instructions from processor-clock ticks (exact to one tick, 40 instructions).
uint64_t instructions_since(uint64_t start_ticks) {
  return (board::ticks() - start_ticks) * board::kInstructionsPerTick;
}

// "name value" on one line, the format scripts/target-report reads.
void report(const char* name, uint64_t value) { target_text::Line(print) << name << " " << value; }

kingpin::tables::CornerTables g_tables;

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

}  // namespace

int kingpin::board::image_main() {
  board::start_ticks();
  report("instructions_per_tick", calibration_instructions_per_tick());

  const kingpin::CornerGeometry<F> g = default_corner::geometry();
  board::paint_stack();
  uint64_t t0 = board::ticks();
  const kingpin::module::ConfigureResult r =
      kingpin::module::configure(g, default_corner::domain(), g_tables);
  report("table_build_front_corner_instructions", instructions_since(t0));
  report("table_build_stack_bytes", board::stack_used());
  if (r.status != kingpin::module::ConfigureStatus::ok) return 1;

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
  // Alignment + SteeringAxis encoded and handed to the sink.
  NullSink bus;
  kingpin::hal::ManualClock clock;
  kingpin::module::Module m(bus, clock);
  m.set_corner(kingpin::can::Corner::FL, &g_tables);
  m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId, 500, 0, 0));
  kingpin::can::CanFrame frames[16];
  for (uint32_t i = 0; i < 16; ++i)
    frames[i] = kingpin::can::encode_sensor(kingpin::can::kRideHeightId,
                                            static_cast<int32_t>(i) * 300 - 2000, 0,
                                            static_cast<uint8_t>(i));
  board::paint_stack();
  t0 = board::ticks();
  for (uint32_t i = 0; i < kReps; ++i) m.on_frame(frames[i % 16]);
  report("frame_to_two_frames_instructions", instructions_since(t0) / kReps);
  report("frame_path_stack_bytes", board::stack_used());
  return 0;
}
