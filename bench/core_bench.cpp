// Speed of the real-time core on the host (x86-64), default geometry:
//   build/host/bench/kingpin_bench_core
// On-target instruction counts: scripts/target-report.
#include <benchmark/benchmark.h>

#include <memory>

#include "calibration/host_tables.hpp"
#include "common/fixed_convert.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "model/geometry_file.hpp"
#include "module/configure.hpp"
#include "tables/corner_tables.hpp"

namespace {

using kingpin::fixed::Fixed;

const kingpin::host::LoadedCorner& file() {
  static const kingpin::host::LoadedCorner f =
      kingpin::host::load_geometry(KINGPIN_SOURCE_DIR "/examples/fs_front.toml");
  return f;
}

const kingpin::Linkage<Fixed>& linkage() {
  static const kingpin::Linkage<Fixed> k = [] {
    kingpin::Linkage<Fixed> out{};
    kingpin::make_linkage(kingpin::host::to_fixed(file().design.geometry), out);
    return out;
  }();
  return k;
}

// One table estimate: the module's per-frame computation.
void BM_TableEstimate(benchmark::State& state) {
  static const std::unique_ptr<kingpin::tables::CornerTables> t =
      kingpin::host::build_corner_tables(file().design, kingpin::host::build_linkage(file()),
                                         file().source);
  int64_t i = 0;
  for (auto _ : state) {
    const Fixed travel =
        Fixed::from_raw((i * 1000003) % (int64_t{120} << 24) - (int64_t{60} << 24));
    const Fixed rack = Fixed::from_raw((i * 7919) % (int64_t{40} << 24) - (int64_t{20} << 24));
    benchmark::DoNotOptimize(kingpin::tables::estimate(*t, travel, rack));
    ++i;
  }
  state.counters["estimates/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TableEstimate);

// One fixed-point solve as the table build does it: a warm start 2.5 mm
// of rack from a solved neighbour.
void BM_FixedSolveWarm(benchmark::State& state) {
  const kingpin::Linkage<Fixed>& k = linkage();
  kingpin::Pose<Fixed> base = kingpin::design_pose(k);
  const kingpin::Target<Fixed> from = {Fixed(), Fixed()};
  const kingpin::Target<Fixed> to = {Fixed(), Fixed::from_ratio(5, 2)};
  for (auto _ : state) {
    kingpin::Pose<Fixed> p = base;
    benchmark::DoNotOptimize(kingpin::march(k, p, from, to));
  }
}
BENCHMARK(BM_FixedSolveWarm)->Unit(benchmark::kMicrosecond);

// A cold fixed-point solve: from design to the domain's far corner.
void BM_FixedSolveCold(benchmark::State& state) {
  const kingpin::Linkage<Fixed>& k = linkage();
  const kingpin::Target<Fixed> far = {Fixed::from_int(60), Fixed::from_int(20)};
  for (auto _ : state) {
    kingpin::Pose<Fixed> p = kingpin::design_pose(k);
    benchmark::DoNotOptimize(kingpin::march(k, p, {Fixed(), Fixed()}, far));
  }
}
BENCHMARK(BM_FixedSolveCold)->Unit(benchmark::kMicrosecond);

// One table build: configure() over the example's domain: 21 x 21 nodes, 502 check points.
void BM_TableBuild(benchmark::State& state) {
  const kingpin::CornerGeometry<Fixed> g = kingpin::host::to_fixed(file().design.geometry);
  const kingpin::tables::Domain d = kingpin::host::table_domain(file().design);
  auto t = std::make_unique<kingpin::tables::CornerTables>();
  for (auto _ : state) benchmark::DoNotOptimize(kingpin::module::configure(g, d, *t));
  state.counters["table_bytes"] = static_cast<double>(sizeof t->coefficients);
}
BENCHMARK(BM_TableBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
