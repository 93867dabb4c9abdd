// An allocation-free in-memory CAN bus: the frames a script injects come out
// of receive(), and the frames the module sends (it is the module's
// FrameSink) queue up for take_sent(). Fixed capacity, no heap, freestanding
// headers only, so the same bus runs on a microcontroller and on the host.
// A full queue refuses the frame (the module counts a refused send).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "can/can_frame.hpp"
#include "module/interfaces.hpp"

namespace kingpin::hal {

// A first-in first-out ring of frames with room for Capacity.
template <size_t Capacity>
class FrameRing {
 public:
  bool push(const can::CanFrame& f) {
    if (count_ == Capacity) return false;
    frames_[(head_ + count_) % Capacity] = f;
    ++count_;
    return true;
  }
  bool pop(can::CanFrame& f) {
    if (count_ == 0) return false;
    f = frames_[head_];
    head_ = (head_ + 1) % Capacity;
    --count_;
    return true;
  }
  size_t size() const { return count_; }

 private:
  can::CanFrame frames_[Capacity] = {};
  size_t head_ = 0;
  size_t count_ = 0;
};

template <size_t Capacity>
class StaticMemoryBus final : public module::FrameSink {
 public:
  // The bus side: a frame arrives (false when the receive queue is full).
  bool inject(const can::CanFrame& f) { return received_.push(f); }
  // The node side: the next received frame, if any.
  bool receive(can::CanFrame& f) { return received_.pop(f); }
  // The node sends; false when the transmit queue is full.
  bool send(const can::CanFrame& f) override { return sent_.push(f); }
  // The bus side: the next frame the node sent, if any.
  bool take_sent(can::CanFrame& f) { return sent_.pop(f); }

 private:
  FrameRing<Capacity> received_;
  FrameRing<Capacity> sent_;
};

// A clock the caller sets: simulated time for scripted runs.
class ManualClock final : public module::Clock {
 public:
  uint64_t now_us() const override { return now_us_; }
  void set(uint64_t now_us) { now_us_ = now_us; }

 private:
  uint64_t now_us_ = 0;
};

}  // namespace kingpin::hal
