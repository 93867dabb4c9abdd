// The module's time in the bridge (HAL in-memory bus): sensors are judged
// by when their frames reached the bus (kernel timestamps), not by when the
// bridge got round to them. A bridge held up by the scheduler, after
// reading or with frames waiting in its socket, or while it reads the
// clocks, sees no sensor go stale or silent that was not so on the bus.
#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "unit/bridge_rig.hpp"

#include "CppUTest/TestHarness.h"

using bridge_rig::BridgeRig;
using fake_bus::AlignmentMsg;
using kingpin::can::Corner;

TEST_GROUP(BridgeClock) { BridgeRig rig; };

TEST(BridgeClock, ABridgeHeldUpAfterReadingDoesNotSeeItsSensorsGoSilent) {
  // Under load the scheduler may stop the bridge between its last read and
  // its tick for longer than the 30 ms timeout: the tick must judge the
  // sensors as of the read, not declare them silent.
  rig.step();
  rig.preempt_us = 40000;
  for (int i = 0; i < 5; ++i) {
    rig.push_rack(1.0);
    rig.push_travel(Corner::fl, 2.0);
    rig.push_travel(Corner::rl, 2.0);
    rig.step();
  }
  LONGS_EQUAL(0, rig.module().timeouts);
  const std::vector<AlignmentMsg> fl = rig.alignments(Corner::fl, 9);
  LONGS_EQUAL(5, fl.size());
  for (const AlignmentMsg& m : fl) CHECK(m.valid && !m.sensor_fault);
  LONGS_EQUAL(5, rig.alignments(Corner::rl, 9).size());
}

TEST(BridgeClock, FramesThatWaitedInTheSocketAreJudgedByTheirArrival) {
  // The bridge starved of CPU for 40 ms while a cycle's frames reach the
  // bus: the rack (read before the stall) and FR (read after it) arrived
  // 1 ms apart, so FR's answer is valid, the rack fresh.
  rig.step();
  const uint64_t r = rig.realtime;
  rig.bus.push(rig.sensor(fake_bus::kRack, 100, r));
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fl), 100, r + 500));
  rig.advance_ms(1);
  rig.step();
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fr), 100, r + 1000));
  rig.bus.push(rig.sensor(fake_bus::kRack, 100, r + 10000));
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fl), 100, r + 10500));
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fr), 100, r + 11000));
  rig.advance_ms(40);
  rig.step();
  const std::vector<AlignmentMsg> fr = rig.alignments(Corner::fr, 9);
  LONGS_EQUAL(2, fr.size());
  CHECK(fr[0].valid && !fr[0].rack_stale);
  CHECK(fr[1].valid);
  // Nothing arrived for 30 ms by the time of the read: the sensors have
  // gone silent since (their next frames start a new sequence).
  LONGS_EQUAL(0, rig.module().rejected_counter);
}

TEST(BridgeClock, AFrameArrivingDuringTheReadIsPlacedAtItsArrival) {
  // FR reaches the kernel 30.5 ms after the rack, while the bridge is in the
  // receive that returns it (the call takes 2 ms): it is placed at its
  // arrival, so the rack is stale for it. Placed at the start of the read
  // (29 ms after the rack) it would wrongly be valid.
  rig.step();
  const uint64_t r = rig.realtime;
  rig.bus.push(rig.sensor(fake_bus::kRack, 100, r));
  rig.step();
  rig.advance_ms(29);
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fr), 100, r + 30500));
  bool once = true;
  rig.bus.on_receive([&] {
    if (once) rig.advance_ms(2);
    once = false;
  });
  rig.step();
  const std::vector<AlignmentMsg> fr = rig.alignments(Corner::fr, 9);
  LONGS_EQUAL(1, fr.size());
  CHECK(!fr[0].valid);
  CHECK(fr[0].rack_stale);
}

TEST(BridgeClock, ABacklogLeftForTheNextTurnIsNotOvertakenByTheTick) {
  // The bridge comes back 40 ms late to a socket holding the rack, more
  // frames than one turn reads, then FR, all within 0.2 ms. The turn's tick
  // must not move the time past the frames still waiting: FR, read next
  // turn, is 0.2 ms after the rack and valid.
  rig.step();
  const uint64_t r = rig.realtime;
  rig.bus.push(rig.sensor(fake_bus::kRack, 100, r));
  const int backlog = 64 * 64;  // Bridge::kMaxBatchesPerStep batches of 64
  for (int i = 0; i < backlog; ++i)
    rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::rl), 100, r + 100));
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fr), 100, r + 200));
  rig.advance_ms(40);
  rig.step();
  CHECK(rig.module().rx < static_cast<uint32_t>(backlog + 2));  // the backlog spans two turns
  rig.step();
  LONGS_EQUAL(backlog + 2, rig.module().rx);
  std::vector<AlignmentMsg> answers;  // to FR's frame, not its silence reports
  for (const AlignmentMsg& m : rig.alignments(Corner::fr, 9))
    if (!m.sensor_fault) answers.push_back(m);
  LONGS_EQUAL(1, answers.size());
  CHECK(answers[0].valid && !answers[0].rack_stale);
}

TEST(BridgeClock, AReadingOfTheClocksHeldUpDoesNotMisplaceFrames) {
  // Held up 25 ms while reading the clocks, the bridge would place FR
  // more than 10 ms late, over 30 ms after the rack: stale.
  rig.step();
  const uint64_t r = rig.realtime;
  rig.bus.push(rig.sensor(fake_bus::kRack, 100, r));
  rig.step();
  rig.advance_ms(20);
  rig.bus.push(rig.sensor(fake_bus::id_of(fake_bus::kRideHeight, Corner::fr), 100, r + 20000));
  rig.preempt_us = 25000;
  rig.step();
  const std::vector<AlignmentMsg> fr = rig.alignments(Corner::fr, 9);
  LONGS_EQUAL(1, fr.size());
  CHECK(fr[0].valid && !fr[0].rack_stale);
}
