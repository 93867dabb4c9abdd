// The bridge when the link fails (HAL in-memory bus): the interface going
// down (ENETDOWN) or away (ENODEV) is reported once, survived without
// spinning, and work resumes when it is back, reported once more; what
// could not be sent meanwhile is discarded and counted, never retried
// forever; a second outage is reported again.
#include <stddef.h>
#include <stdint.h>

#include <string>
#include <vector>

#include "unit/bridge_rig.hpp"

#include "CppUTest/TestHarness.h"

using bridge_rig::BridgeRig;
using bridge_rig::contains;
using bridge_rig::kWaitMs;
using fake_bus::AlignmentMsg;
using kingpin::can::Corner;
using kingpin::hal::BusStatus;

namespace {

// Every frame the module produced was sent, or counted as a send error
// (with no ENOBUFS retries in play, each unsent frame exactly once).
void check_every_frame_accounted(BridgeRig& rig) {
  const kingpin::host::BridgeStats& st = rig.bridge.stats();
  LONGS_EQUAL(rig.sent(), st.tx);
  LONGS_EQUAL(rig.module().tx + rig.module().tx_failed - rig.sent(), st.tx_errors);
}

// An outage of `steps` turns of 10 ms: receive reports `status` on each turn
// (as SocketCanBus does while its socket is closed) when `every_turn`, else
// once; every send fails with it.
void outage(BridgeRig& rig, BusStatus status, int steps, bool every_turn) {
  rig.bus.fail_sends(status, 100000);
  for (int i = 0; i < steps; ++i) {
    if (every_turn || i == 0) rig.bus.push_status(status);
    rig.advance_ms(10);
    rig.step();
    // Nothing is left waiting to be retried: each turn waits the full time.
    LONGS_EQUAL(kWaitMs, rig.bus.last_wait_ms());
  }
}

void resume_and_check_answers(BridgeRig& rig) {
  rig.bus.clear_send_failures();
  const size_t before = rig.sent();
  rig.push_rack(1.0);
  rig.push_travel(Corner::fl, 3.0);
  rig.push_travel(Corner::rr, -3.0);
  rig.advance_ms(1);
  rig.step();
  const std::vector<AlignmentMsg> fl = rig.alignments(Corner::fl, before);
  const std::vector<AlignmentMsg> rr = rig.alignments(Corner::rr, before);
  LONGS_EQUAL(1, fl.size());
  LONGS_EQUAL(1, rr.size());
  CHECK(fl[0].valid);
  CHECK(rr[0].valid);
}

}  // namespace

TEST_GROUP(BridgeLink) { BridgeRig rig; };

TEST(BridgeLink, InterfaceDownIsReportedOnceSurvivedAndResumed) {
  rig.step();
  const size_t first = rig.sent();
  CHECK(rig.reports.empty());

  outage(rig, BusStatus::interface_down, 30, false);
  LONGS_EQUAL(1, rig.reports.size());
  CHECK_TEXT(contains(rig.reports[0], "down"), rig.reports[0].c_str());
  LONGS_EQUAL(first, rig.sent());
  // The module kept running: 10 Hz frames and ModuleStatus were produced
  // (and could not be sent).
  CHECK(rig.bridge.stats().tx_errors >= 3 * 9);
  check_every_frame_accounted(rig);

  resume_and_check_answers(rig);
  LONGS_EQUAL(2, rig.reports.size());
  CHECK(rig.reports[1] != rig.reports[0]);
  check_every_frame_accounted(rig);
}

TEST(BridgeLink, InterfaceGoneIsReportedOnceSurvivedAndResumed) {
  rig.step();
  outage(rig, BusStatus::interface_gone, 30, true);
  LONGS_EQUAL(1, rig.reports.size());
  CHECK_TEXT(contains(rig.reports[0], "gone"), rig.reports[0].c_str());
  check_every_frame_accounted(rig);

  resume_and_check_answers(rig);
  LONGS_EQUAL(2, rig.reports.size());
  check_every_frame_accounted(rig);
}

TEST(BridgeLink, ASecondOutageIsReportedAgain) {
  rig.step();
  outage(rig, BusStatus::interface_down, 5, false);
  resume_and_check_answers(rig);
  outage(rig, BusStatus::interface_gone, 5, true);
  resume_and_check_answers(rig);
  LONGS_EQUAL(4, rig.reports.size());
  CHECK(contains(rig.reports[0], "down"));
  CHECK(contains(rig.reports[2], "gone"));
  check_every_frame_accounted(rig);
}

TEST(BridgeLink, DownThenGoneIsReportedAsItChanges) {
  // Deleting an interface that is up: ENETDOWN first, then ENODEV.
  rig.step();
  outage(rig, BusStatus::interface_down, 3, false);
  outage(rig, BusStatus::interface_gone, 5, true);
  LONGS_EQUAL(2, rig.reports.size());
  CHECK(contains(rig.reports[0], "down"));
  CHECK(contains(rig.reports[1], "gone"));
  resume_and_check_answers(rig);
  LONGS_EQUAL(3, rig.reports.size());
  check_every_frame_accounted(rig);
}

TEST(BridgeLink, AnOutageSeenOnlyBySendIsReported) {
  rig.step();
  outage(rig, BusStatus::interface_down, 12, false);
  LONGS_EQUAL(1, rig.reports.size());
  check_every_frame_accounted(rig);
}

TEST(BridgeLink, FramesWaitingOnEnobufsAreDiscardedWhenTheLinkGoesDown) {
  rig.step();
  rig.bus.fail_sends(BusStatus::would_block, 2);
  rig.push_travel(Corner::rl, 1.0);
  rig.push_travel(Corner::rr, 1.0);
  rig.step();  // 4 frames wait
  rig.advance_ms(1);
  rig.step();
  LONGS_EQUAL(2, rig.failed_attempts());
  rig.bus.fail_sends(BusStatus::interface_down, 1);
  rig.advance_ms(1);
  rig.step();  // the link is down: the 4 are dropped, counted
  LONGS_EQUAL(1, rig.reports.size());
  const kingpin::host::BridgeStats& st = rig.bridge.stats();
  LONGS_EQUAL(2 + 4, st.tx_errors);
  LONGS_EQUAL(0, st.latency.count());
  rig.advance_ms(1);
  rig.step();  // nothing waits any more: no retry, the full wait
  LONGS_EQUAL(kWaitMs, rig.bus.last_wait_ms());
}

TEST(BridgeLink, InputIsCountedThroughAnOutage) {
  rig.step();
  rig.bus.fail_sends(BusStatus::interface_down, 100000);
  for (int i = 0; i < 5; ++i) {
    rig.push_travel(Corner::rl, 1.0);
    rig.bus.push_status(BusStatus::interface_down);
    rig.advance_ms(10);
    rig.step();
  }
  for (int i = 0; i < 10; ++i) rig.step();
  const kingpin::host::BridgeStats& st = rig.bridge.stats();
  LONGS_EQUAL(5, st.rx);
  LONGS_EQUAL(5, st.used);
  LONGS_EQUAL(st.rx, st.used + st.rejected);
  check_every_frame_accounted(rig);
}
