// A corner whose configuration failed (module::configure over budget, or a
// refused geometry): the module keeps no tables for it and ignores its
// frames, ModuleStatus.State says ConfigFault, and ModuleConfig, right
// after every ModuleStatus, names the corner and the check's worst error.
// Decoded here by hand with the reference bit reader (fake_bus), from the
// layout the DBC states, not with the codec under test.
#include <string>
#include <vector>

#include "can/messages.hpp"
#include "module/module.hpp"
#include "support/fake_bus.hpp"

#include "CppUTest/TestHarness.h"

using fake_bus::Rig;
using kingpin::can::CanFrame;
using kingpin::can::Corner;
using kingpin::can::CornerConfig;

namespace {

constexpr uint32_t kConfig = 0x2F1;

struct ConfigMsg {
  int corner[4];      // ConfigFL..RR, 4 bits each from bit 0
  int budget_use[4];  // BudgetUseFL..RR, 8 bits each from bit 16
  int damper[4];      // DamperFL..RR, bits 52..55
  int counter;
};

ConfigMsg decode_config(const CanFrame& f) {
  ConfigMsg m = {};
  for (int i = 0; i < 4; ++i) {
    m.corner[i] = static_cast<int>(fake_bus::ref_get(f.data, 4 * i, 4));
    m.budget_use[i] = static_cast<int>(fake_bus::ref_get(f.data, 16 + 8 * i, 8));
    m.damper[i] = static_cast<int>(fake_bus::ref_get(f.data, 52 + i, 1));
  }
  m.counter = static_cast<int>(fake_bus::ref_get(f.data, 48, 4));
  return m;
}

// The module's frames after ModuleStatus, in order of sending.
std::vector<CanFrame> frames_with_id(const Rig& rig, uint32_t id) {
  std::vector<CanFrame> out;
  for (const CanFrame& f : rig.sink.frames)
    if (f.id == id) out.push_back(f);
  return out;
}

}  // namespace

TEST_GROUP(ModuleConfig) { Rig rig; };

// Every corner configured: no ModuleConfig at all, State as before.
TEST(ModuleConfig, NotSentWhileEveryConfigurationWorked) {
  rig.configure_all();
  rig.run_ms(1000);
  CHECK(rig.sink.count(fake_bus::kStatus) >= 10);
  LONGS_EQUAL(0, rig.sink.count(kConfig));
}

TEST(ModuleConfig, NamesTheCornerThatFailed) {
  rig.configure_all();
  // FR's tables missed the budget by 83 % (1,830 per mille); RR refused.
  rig.module.set_corner_fault(Corner::fr, CornerConfig::over_budget, 1830);
  rig.module.set_corner_fault(Corner::rr, CornerConfig::refused);
  rig.run_ms(300);
  const std::vector<CanFrame> status = frames_with_id(rig, fake_bus::kStatus);
  const std::vector<CanFrame> config = frames_with_id(rig, kConfig);
  CHECK(status.size() >= 3);
  LONGS_EQUAL(status.size(), config.size());
  // Each ModuleConfig right after its ModuleStatus.
  for (size_t i = 0; i + 1 < rig.sink.frames.size(); ++i)
    if (rig.sink.frames[i].id == fake_bus::kStatus) LONGS_EQUAL(kConfig, rig.sink.frames[i + 1].id);
  const int fl_percent = (fake_bus::fs_setup().front.budget_use_permille + 9) / 10;
  const int rl_percent = (fake_bus::fs_setup().rear.budget_use_permille + 9) / 10;
  for (size_t i = 0; i < config.size(); ++i) {
    CHECK(fake_bus::ref_e2e_ok(config[i]));
    const ConfigMsg m = decode_config(config[i]);
    LONGS_EQUAL(static_cast<int>(i % 16), m.counter);
    LONGS_EQUAL(1, m.corner[0]);  // Ok
    LONGS_EQUAL(2, m.corner[1]);  // OverBudget
    LONGS_EQUAL(1, m.corner[2]);
    LONGS_EQUAL(3, m.corner[3]);  // Refused
    LONGS_EQUAL(fl_percent, m.budget_use[0]);
    LONGS_EQUAL(183, m.budget_use[1]);
    LONGS_EQUAL(rl_percent, m.budget_use[2]);
    LONGS_EQUAL(255, m.budget_use[3]);                         // no check to report
    for (int c = 0; c < 4; ++c) LONGS_EQUAL(0, m.damper[c]);   // wheel-travel sensors
    LONGS_EQUAL(4, fake_bus::decode_status(status[i]).state);  // ConfigFault, from the first
  }
  CHECK(fl_percent >= 1 && fl_percent <= 100);
}

// The failed corner's sensor is ignored (counted), never answered; the
// others work as ever.
TEST(ModuleConfig, FailedCornerIsNotAnswered) {
  rig.configure_all();
  rig.module.set_corner_fault(Corner::fr, CornerConfig::over_budget, 2000);
  rig.rack(0.0);
  rig.travel(Corner::fr, 5.0);
  rig.travel(Corner::fl, 5.0);
  LONGS_EQUAL(0, rig.sink.count(fake_bus::id_of(fake_bus::kAlignment, Corner::fr)));
  LONGS_EQUAL(1, rig.sink.count(fake_bus::id_of(fake_bus::kAlignment, Corner::fl)));
  LONGS_EQUAL(1, rig.module.counters().ignored);
  rig.run_ms(500);
  LONGS_EQUAL(0, rig.sink.count(fake_bus::id_of(fake_bus::kAlignment, Corner::fr)));
  LONGS_EQUAL(rig.module.counters().rx,
              rig.module.counters().used + rig.module.counters().rejected());
}

// Percent rounds up (a check at 100.1 % of the budget must not read 100)
// and saturates at 255, which also means "none".
TEST(ModuleConfig, BudgetUseRoundsUpAndSaturates) {
  const int cases[][2] = {{1001, 101}, {1000, 100}, {1, 1},      {0, 0},
                          {2539, 254}, {2541, 255}, {65534, 255}};
  for (const auto& c : cases) {
    Rig r;
    r.module.set_corner_fault(Corner::rl, CornerConfig::over_budget, static_cast<uint16_t>(c[0]));
    r.module.tick();
    const std::vector<CanFrame> config = frames_with_id(r, kConfig);
    LONGS_EQUAL(1, config.size());
    const ConfigMsg m = decode_config(config[0]);
    LONGS_EQUAL(c[1], m.budget_use[2]);
    LONGS_EQUAL(0, m.corner[0]);  // the others not configured
    LONGS_EQUAL(2, m.corner[2]);
  }
}
