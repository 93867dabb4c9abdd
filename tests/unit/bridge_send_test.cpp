// The bridge's send path on the HAL's in-memory bus: ENOBUFS (would_block)
// is retried on later turns and counted, and never stops the receive path;
// the send queue is bounded and what it refuses is counted; a frame the bus
// refuses outright is dropped, the rest go on; a large backlog of input is
// answered in full, in bounded turns.
#include <stddef.h>
#include <stdint.h>

#include <string>
#include <vector>

#include "unit/bridge_rig.hpp"

#include "CppUTest/TestHarness.h"

using bridge_rig::BridgeRig;
using bridge_rig::kQueueBound;
using bridge_rig::kWaitMs;
using fake_bus::AlignmentMsg;
using kingpin::can::CanFrame;
using kingpin::can::Corner;
using kingpin::hal::BusStatus;

TEST_GROUP(BridgeSend) { BridgeRig rig; };

TEST(BridgeSend, EnobufsIsRetriedLaterAndCountedWhileReceiveGoesOn) {
  rig.step();  // the first tick: 10 Hz frames of the silent corners, ModuleStatus
  const size_t first = rig.sent();
  CHECK(first > 0);

  rig.bus.fail_sends(BusStatus::would_block, 3);
  rig.push_rack(0.0);
  rig.push_travel(Corner::fl, 10.0, rig.realtime - 100);
  rig.step();  // received; the send fails (1)
  LONGS_EQUAL(2, rig.module().rx);
  LONGS_EQUAL(first, rig.sent());
  LONGS_EQUAL(1, rig.failed_attempts());

  rig.advance_ms(1);
  rig.push_travel(Corner::fr, -10.0, rig.realtime - 50);
  rig.step();  // a short wait only, the new frame is received; the send fails (2)
  CHECK(rig.bus.last_wait_ms() >= 1);
  CHECK(rig.bus.last_wait_ms() < kWaitMs);
  LONGS_EQUAL(3, rig.module().rx);
  LONGS_EQUAL(3, rig.module().used);
  LONGS_EQUAL(first, rig.sent());
  LONGS_EQUAL(2, rig.failed_attempts());

  rig.advance_ms(1);
  rig.step();  // fails (3)
  rig.advance_ms(1);
  rig.step();  // goes through, in order
  CHECK(rig.bus.last_wait_ms() >= 1);
  const std::vector<CanFrame>& s = rig.bus.sent();
  LONGS_EQUAL(first + 4, s.size());
  LONGS_EQUAL(fake_bus::id_of(fake_bus::kAlignment, Corner::fl), s[first].id);
  LONGS_EQUAL(fake_bus::id_of(fake_bus::kSteering, Corner::fl), s[first + 1].id);
  LONGS_EQUAL(fake_bus::id_of(fake_bus::kAlignment, Corner::fr), s[first + 2].id);
  LONGS_EQUAL(fake_bus::id_of(fake_bus::kSteering, Corner::fr), s[first + 3].id);
  CHECK(fake_bus::decode_alignment(s[first]).valid);
  CHECK(fake_bus::decode_alignment(s[first + 2]).valid);

  const kingpin::host::BridgeStats& st = rig.bridge.stats();
  LONGS_EQUAL(3, st.tx_errors);
  LONGS_EQUAL(rig.sent(), st.tx);
  LONGS_EQUAL(0, rig.module().tx_failed);
  // Latency runs to the send that went through, not to the first attempt.
  LONGS_EQUAL(2, st.latency.count());
  LONGS_EQUAL(3100, st.latency.max());
  LONGS_EQUAL(2050, st.latency.percentile(0.5));

  rig.advance_ms(1);
  rig.step();  // nothing waits: the full wait again
  LONGS_EQUAL(kWaitMs, rig.bus.last_wait_ms());
}

TEST(BridgeSend, OneAttemptPerTurnWhileTheQueueIsFull) {
  rig.step();
  rig.bus.fail_sends(BusStatus::would_block, 1000);
  rig.push_travel(Corner::rl, 5.0);
  rig.step();
  const int attempts = rig.bus.send_attempts();
  for (int i = 0; i < 10; ++i) {
    rig.advance_ms(1);
    rig.step();
  }
  // A retry per turn, each after a short wait: no spinning on ENOBUFS.
  LONGS_EQUAL(attempts + 10, rig.bus.send_attempts());
  CHECK(rig.bus.last_wait_ms() >= 1);
}

TEST(BridgeSend, TheQueueIsBoundedAndReceiveGoesOnWhenItIsFull) {
  rig.step();
  const size_t first = rig.sent();
  rig.bus.fail_sends(BusStatus::would_block, 100000);
  for (int i = 0; i < 2500; ++i) rig.push_travel(Corner::rl, (i % 100) * 0.1);
  rig.step();
  LONGS_EQUAL(2500, rig.module().rx);
  LONGS_EQUAL(2500, rig.module().used);
  // 5000 answers: the queue holds its bound, the module counts the rest.
  LONGS_EQUAL(first, rig.sent());
  LONGS_EQUAL(kQueueBound, rig.module().tx - first);
  CHECK(rig.module().tx_failed >= 5000 - kQueueBound);
  const kingpin::host::BridgeStats& st = rig.bridge.stats();
  LONGS_EQUAL(rig.failed_attempts() + rig.module().tx_failed, st.tx_errors);

  // Sends still failing, the queue full: frames are still received and used.
  for (int i = 0; i < 100; ++i) rig.push_travel(Corner::rr, 1.0);
  rig.advance_ms(1);
  rig.step();
  LONGS_EQUAL(2600, rig.module().rx);
  LONGS_EQUAL(2600, rig.module().used);
  LONGS_EQUAL(kQueueBound, rig.module().tx - first);

  rig.bus.clear_send_failures();
  rig.advance_ms(1);
  rig.step();
  LONGS_EQUAL(first + kQueueBound, rig.sent());
  LONGS_EQUAL(rig.sent(), rig.bridge.stats().tx);
  LONGS_EQUAL(rig.failed_attempts() + rig.module().tx_failed, rig.bridge.stats().tx_errors);
  LONGS_EQUAL(rig.bridge.stats().rx, rig.bridge.stats().used + rig.bridge.stats().rejected);
}

TEST(BridgeSend, AFrameTheBusRefusesIsDroppedAndTheRestGoOn) {
  rig.step();
  const size_t first = rig.sent();
  rig.bus.fail_sends(BusStatus::error, 1);
  rig.push_travel(Corner::rl, 5.0);
  rig.step();
  LONGS_EQUAL(first + 1, rig.sent());
  LONGS_EQUAL(fake_bus::id_of(fake_bus::kSteering, Corner::rl), rig.bus.sent()[first].id);
  LONGS_EQUAL(1, rig.bridge.stats().tx_errors);
  CHECK(rig.reports.size() <= 1);  // an error may be reported, once
}

TEST(BridgeSend, ABacklogOfInputIsAnsweredInFull) {
  rig.step();
  const size_t first = rig.sent();
  rig.push_rack(2.0);
  for (int i = 0; i < 3000; ++i) rig.push_travel(Corner::fl, (i % 200) * 0.2 - 20.0);
  rig.step();
  // Everything read in one turn, every ride-height frame answered, valid.
  LONGS_EQUAL(3001, rig.module().rx);
  const std::vector<AlignmentMsg> a = rig.alignments(Corner::fl, first);
  LONGS_EQUAL(3000, a.size());
  for (const AlignmentMsg& m : a) CHECK(m.valid);
  LONGS_EQUAL(0, rig.module().tx_failed);
  LONGS_EQUAL(0, rig.bridge.stats().tx_errors);
  LONGS_EQUAL(3000, rig.bridge.stats().latency.count());
}

TEST(BridgeSend, ATurnReadsABoundedAmountAndTicksBetween) {
  rig.step();
  for (int i = 0; i < 20000; ++i) rig.push_travel(Corner::rl, 1.0);
  rig.advance_ms(100);
  const size_t status_before = rig.bus.sent().size();
  rig.step();
  const uint32_t after_one = rig.module().rx;
  CHECK(after_one > 0);
  CHECK(after_one < 20000);
  // The ModuleStatus was due: the tick ran in the same turn.
  size_t statuses = 0;
  for (size_t i = status_before; i < rig.bus.sent().size(); ++i)
    statuses += rig.bus.sent()[i].id == fake_bus::kStatus ? 1u : 0u;
  LONGS_EQUAL(1, statuses);
  for (int i = 0; i < 20 && rig.module().rx < 20000; ++i) rig.step();
  LONGS_EQUAL(20000, rig.module().rx);
  LONGS_EQUAL(20000, rig.alignments(Corner::rl).size() - 1);  // + the first tick's invalid one
  LONGS_EQUAL(0, rig.bridge.stats().tx_errors);
}
