// The receiver's alive-counter check (4 bits, +1 mod 16 per message).
#include <stdint.h>

#include "can/e2e.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::can::CounterCheck;
using Result = kingpin::can::CounterCheck::Result;

namespace {

void check_result(Result expected, Result got) {
  LONGS_EQUAL(static_cast<int>(expected), static_cast<int>(got));
}

}  // namespace

TEST_GROUP(CanCounterCheck) { CounterCheck c; };

TEST(CanCounterCheck, FirstIsAcceptedWhateverTheValue) {
  for (uint8_t v = 0; v < 16; ++v) {
    CounterCheck fresh;
    check_result(Result::first, fresh.check(v));
  }
}

TEST(CanCounterCheck, NextAndWrap) {
  check_result(Result::first, c.check(13));
  check_result(Result::next, c.check(14));
  check_result(Result::next, c.check(15));
  check_result(Result::next, c.check(0));  // 15 -> 0 wraps
  check_result(Result::next, c.check(1));
  // A long run: every +1 mod 16 is `next`.
  for (int i = 0; i < 40; ++i)
    check_result(Result::next, c.check(static_cast<uint8_t>((2 + i) % 16)));
}

TEST(CanCounterCheck, RepeatedIsRejectedAndKeepsTheSequence) {
  check_result(Result::first, c.check(7));
  check_result(Result::repeated, c.check(7));
  check_result(Result::repeated, c.check(7));
  check_result(Result::next, c.check(8));  // still 7 -> 8
  check_result(Result::repeated, c.check(8));
}

TEST(CanCounterCheck, JumpsCountTheLostFrames) {
  check_result(Result::first, c.check(0));
  check_result(Result::jumped, c.check(3));  // 1 and 2 missed
  LONGS_EQUAL(2, c.lost());
  check_result(Result::next, c.check(4));    // the sequence continues from 3
  check_result(Result::jumped, c.check(2));  // 4 -> 2 wraps: 5..15, 0, 1 missed (13)
  LONGS_EQUAL(13, c.lost());
  check_result(Result::jumped, c.check(4));  // +2: one lost
  LONGS_EQUAL(1, c.lost());
  check_result(Result::jumped, c.check(3));  // +15 mod 16: the largest jump
  LONGS_EQUAL(14, c.lost());
}

TEST(CanCounterCheck, JumpAcrossWrap) {
  check_result(Result::first, c.check(14));
  check_result(Result::jumped, c.check(1));  // 15 and 0 missed
  LONGS_EQUAL(2, c.lost());
}

TEST(CanCounterCheck, EveryDelta) {
  for (int last = 0; last < 16; ++last) {
    for (int delta = 0; delta < 16; ++delta) {
      CounterCheck k;
      k.check(static_cast<uint8_t>(last));
      const Result r = k.check(static_cast<uint8_t>((last + delta) % 16));
      if (delta == 0) {
        check_result(Result::repeated, r);
      } else if (delta == 1) {
        check_result(Result::next, r);
      } else {
        check_result(Result::jumped, r);
        LONGS_EQUAL(delta - 1, k.lost());
      }
    }
  }
}

TEST(CanCounterCheck, ResetStartsAgain) {
  check_result(Result::first, c.check(5));
  check_result(Result::next, c.check(6));
  c.reset();
  check_result(Result::first, c.check(6));  // would be `repeated` without the reset
  check_result(Result::next, c.check(7));
  c.reset();
  check_result(Result::first, c.check(2));  // would be a jump without the reset
}
