// `kingpin replay`'s engine: the module over logged frames with the log's
// time as its clock. Values against the exact double solver (independent
// of the tables) within the tables' accuracy plus the DBC resolution; the
// right corner's mirrored rack; the 10 Hz invalid rows of a silent corner
// falling at the times the ticks every 10 ms of log time put them; and the
// CSV text of a row worked by hand.
#include <stdint.h>

#include <cmath>
#include <string>
#include <vector>

#include "calibration/module_setup.hpp"
#include "canlog/candump_log.hpp"
#include "replay/replay.hpp"
#include "support/fake_bus.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::LogFrame;
using kingpin::host::ReplayDecoded;
using kingpin::host::Replayer;
using kingpin::host::ReplayRow;

namespace {

LogFrame at(uint64_t t_us, uint32_t id, double mm, uint8_t counter) {
  LogFrame l;
  l.time_us = t_us;
  l.iface = "vcan0";
  l.frame = fake_bus::ref_sensor_frame(id, fake_bus::raw_mm(mm), 0, counter);
  return l;
}

kingpin::host::ModuleTables fs_tables() {
  kingpin::host::CornerFiles files;
  files.front = fixed_helpers::example_path("fs_front.toml");
  files.rear = fixed_helpers::example_path("fs_rear.toml");
  return kingpin::host::build_module_tables(files);
}

// Table accuracy (docs/core.md: within 0.005 deg, 0.05 mm) plus half a DBC step.
void check_against_exact(const ReplayRow& r, const fake_bus::Exact& e) {
  const ReplayDecoded v = kingpin::host::decode_replay_row(r);
  DOUBLES_EQUAL(e.camber_deg, v.camber_deg, 0.005 + 0.0005);
  DOUBLES_EQUAL(e.toe_deg, v.toe_deg, 0.005 + 0.001);
  DOUBLES_EQUAL(e.caster_deg, v.caster_deg, 0.005 + 0.0005);
  DOUBLES_EQUAL(e.kpi_deg, v.kpi_deg, 0.005 + 0.0005);
  DOUBLES_EQUAL(e.scrub_mm, v.scrub_mm, 0.05 + 0.005);
  DOUBLES_EQUAL(e.trail_mm, v.trail_mm, 0.05 + 0.005);
}

}  // namespace

TEST_GROUP(Replay){};

TEST(Replay, RowsCarryTheModulesEstimatesAtLogTime) {
  const kingpin::host::ModuleTables tables = fs_tables();
  std::vector<ReplayRow> rows;
  Replayer replay(tables, [&](const ReplayRow& r) { rows.push_back(r); });
  const uint64_t t0 = 1700000000000000ull;
  // The bridge's first tick, before any frame, reports all four corners silent.
  CHECK(replay.feed(at(t0, 0x130, 8.0, 0)));
  LONGS_EQUAL(4, rows.size());
  for (const ReplayRow& r : rows) CHECK_FALSE(kingpin::host::decode_replay_row(r).valid);
  rows.clear();
  CHECK(replay.feed(at(t0 + 100, 0x120, 20.0, 0)));
  CHECK(replay.feed(at(t0 + 200, 0x121, -15.0, 0)));
  CHECK(replay.feed(at(t0 + 300, 0x122, 30.0, 0)));
  LONGS_EQUAL(3, rows.size());
  UNSIGNED_LONGLONGS_EQUAL(t0 + 100, rows[0].time_us);
  LONGS_EQUAL(0, rows[0].corner);
  LONGS_EQUAL(1, rows[1].corner);
  LONGS_EQUAL(2, rows[2].corner);
  const fake_bus::FsSetup& fs = fake_bus::fs_setup();
  check_against_exact(rows[0], fake_bus::exact(fs.front_linkage, 20.0, 8.0));
  // The right corner is the front mirrored: it sees the rack negated.
  check_against_exact(rows[1], fake_bus::exact(fs.front_linkage, -15.0, -8.0));
  check_against_exact(rows[2], fake_bus::exact(fs.rear_linkage, 30.0, 0.0));
  for (const ReplayRow& r : rows) {
    const ReplayDecoded v = kingpin::host::decode_replay_row(r);
    CHECK(v.valid);
    CHECK_FALSE(v.sensor_fault);
    CHECK_FALSE(v.clamped);
    CHECK_FALSE(v.rack_stale);
  }
  LONGS_EQUAL(4, replay.counters().used);
}

TEST(Replay, ASilentCornerReportsInvalidAt10HzOfLogTime) {
  const kingpin::host::ModuleTables tables = fs_tables();
  std::vector<ReplayRow> rows;
  Replayer replay(tables, [&](const ReplayRow& r) {
    if (r.corner == 2) rows.push_back(r);
  });
  // RL every 10 ms up to 100 ms, then nothing at all until a rack frame at 1 s:
  // the ticks in the gap find it silent once 30 ms have passed (at 140 ms),
  // then every 100 ms.
  uint8_t counter = 0;
  for (uint64_t t = 0; t <= 100000; t += 10000) {
    CHECK(replay.feed(at(t, 0x122, 1.0, counter)));
    counter = static_cast<uint8_t>((counter + 1) & 15);
  }
  rows.clear();
  CHECK(replay.feed(at(1000000, 0x130, 0.0, 0)));
  LONGS_EQUAL(9, rows.size());  // 140, 240, ..., 940 ms
  for (size_t i = 0; i < rows.size(); ++i) {
    UNSIGNED_LONGLONGS_EQUAL(140000 + 100000 * i, rows[i].time_us);
    const ReplayDecoded v = kingpin::host::decode_replay_row(rows[i]);
    CHECK_FALSE(v.valid);
    CHECK(v.sensor_fault);
  }
  LONGS_EQUAL(1, replay.counters().timeouts);
}

TEST(Replay, ALongGapIsOneSilenceNotARowPer100Ms) {
  const kingpin::host::ModuleTables tables = fs_tables();
  std::vector<ReplayRow> rows;
  Replayer replay(tables, [&](const ReplayRow& r) { rows.push_back(r); });
  // Every corner at 1 s, then nothing for an hour (before: 36,000 silent
  // rows per corner, ticked every 10 ms through the gap).
  for (uint32_t id = 0x120; id < 0x124; ++id) CHECK(replay.feed(at(1000000, id, 1.0, 0)));
  rows.clear();
  const uint64_t later = 1000000 + 3600ull * 1000000;
  CHECK(replay.feed(at(later, 0x130, 0.0, 0)));
  // In the gap's first second each corner times out (at 1.04 s) and
  // reports at 10 Hz: 1.04, 1.14, ..., 1.94 s (10 rows); at the next frame
  // each reports its silence once more.
  size_t in_gap[4] = {}, at_frame[4] = {};
  for (const ReplayRow& r : rows) {
    CHECK_FALSE(kingpin::host::decode_replay_row(r).valid);
    if (r.time_us == later) {
      ++at_frame[r.corner];
    } else {
      CHECK(r.time_us >= 1040000 && r.time_us <= 1000000 + kingpin::host::kGapTickedUs);
      ++in_gap[r.corner];
    }
  }
  for (int c = 0; c < 4; ++c) {
    LONGS_EQUAL(10, in_gap[c]);
    LONGS_EQUAL(1, at_frame[c]);
  }
  LONGS_EQUAL(4, replay.counters().timeouts);
  LONGS_EQUAL(1, replay.long_gaps());
  // Frames after the gap are answered as before it.
  rows.clear();
  CHECK(replay.feed(at(later + 10000, 0x120, 1.0, 1)));
  LONGS_EQUAL(1, rows.size());
  CHECK(kingpin::host::decode_replay_row(rows[0]).valid);
}

TEST(Replay, TimeMustNotGoBack) {
  const kingpin::host::ModuleTables tables = fs_tables();
  Replayer replay(tables, [](const ReplayRow&) {});
  CHECK(replay.feed(at(5000, 0x120, 0.0, 0)));
  CHECK(replay.feed(at(5000, 0x121, 0.0, 0)));  // equal is fine
  CHECK_FALSE(replay.feed(at(4999, 0x122, 0.0, 0)));
  LONGS_EQUAL(2, replay.frames());
}

TEST(Replay, CsvRowIsDecodedExactly) {
  ReplayRow r = {};
  r.time_us = 1700000000010000ull;
  r.corner = 3;
  r.alignment = {0x223, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  r.steering = {0x233, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  fake_bus::ref_put(r.alignment.data, 0, 16, static_cast<uint32_t>(-1234) & 0xFFFFu);  // -1.234 deg
  fake_bus::ref_put(r.alignment.data, 16, 16, 7);                                      // 0.014 deg
  fake_bus::ref_put(r.alignment.data, 32, 16, 25);                                     // 0.025 deg
  fake_bus::ref_put(r.alignment.data, 53, 1, 1);                                    // SensorFault
  fake_bus::ref_put(r.alignment.data, 55, 1, 1);                                    // RackStale
  fake_bus::ref_put(r.steering.data, 0, 16, 4028);                                  // 4.028 deg
  fake_bus::ref_put(r.steering.data, 16, 16, static_cast<uint32_t>(-5) & 0xFFFFu);  // -0.05 mm
  fake_bus::ref_put(r.steering.data, 32, 16, 1341);                                 // 13.41 mm
  STRCMP_EQUAL(
      kingpin::host::kReplayHeader,
      "timestamp,corner,camber_deg,toe_deg,caster_deg,kpi_deg,scrub_mm,trail_mm,valid,sensor_fault,"
      "clamped,rack_stale");
  STRCMP_EQUAL("1700000000.010000,RR,-1.234,0.014,0.025,4.028,-0.05,13.41,0,1,0,1",
               kingpin::host::replay_csv_row(r).c_str());
}

TEST(Replay, CarRowsCarryTheRoadFramesFlagsAsSent) {
  ReplayRow r = {};
  r.time_us = 2000000;
  r.corner = 0;
  r.alignment = {0x220, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  r.steering = {0x230, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  r.road_columns = true;
  STRCMP_EQUAL(",road_camber_deg,road_valid,road_clamped,roll_deg,pitch_deg,warp_deg",
               kingpin::host::kReplayRoadHeader);
  // Before the module's first RoadCamber and BodyAttitude: empty cells.
  STRCMP_EQUAL("0000000002.000000,FL,0.000,0.000,0.000,0.000,0.00,0.00,0,0,0,0,,,,,,",
               kingpin::host::replay_csv_row(r).c_str());
  kingpin::can::CanFrame road = {0x240, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  fake_bus::ref_put(road.data, 0, 16, static_cast<uint32_t>(-2345) & 0xFFFFu);  // -2.345 deg
  fake_bus::ref_put(road.data, 52, 1, 1);                                       // Valid
  fake_bus::ref_put(road.data, 54, 1, 1);                                       // Clamped
  kingpin::can::CanFrame attitude = {0x250, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  fake_bus::ref_put(attitude.data, 0, 16, 1500);  // roll 1.5 deg
  fake_bus::ref_put(attitude.data, 16, 16,
                    static_cast<uint32_t>(-250) & 0xFFFFu);  // pitch -0.25 deg
  fake_bus::ref_put(attitude.data, 32, 16, 7);               // warp 0.007 deg
  r.road = road;
  r.attitude = attitude;
  STRCMP_EQUAL(
      "0000000002.000000,FL,0.000,0.000,0.000,0.000,0.00,0.00,0,0,0,0,-2.345,1,1,1.500,-0.250,0."
      "007",
      kingpin::host::replay_csv_row(r).c_str());
}
