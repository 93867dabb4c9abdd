// The clock the bridge gives the core.
#pragma once

#include <cstdint>
#include <functional>

#include "module/interfaces.hpp"

namespace kingpin::host {

// The module's clock, so that it judges the sensors by when their frames
// reached the bus, not by when this process got round to them: a frame
// is at its kernel receive time (real time, placed on the monotonic clock
// by their offset), the tick at the start of the latest read that emptied
// the socket. The scheduler holding the bridge up, with frames waiting in
// the socket or between reading and ticking, then makes no sensor look
// stale or silent; and a backlog left for the next turn is not overtaken
// by a tick. It never goes backwards.
class BusClock final : public module::Clock {
 public:
  explicit BusClock(const module::Clock& base) : base_(base) {}
  uint64_t now_us() const override { return now_; }
  // Just before a read of the bus.
  void before_read() { start_us_ = base_.now_us(); }
  // Just after it, so that every frame it returned (even one that came
  // during the call) arrived before this reading. The offset between the
  // clocks is taken from a real-time reading between two monotonic ones
  // close together (a reading held up in between would misplace every
  // frame).
  void after_read(const std::function<uint64_t()>& realtime_us) {
    const uint64_t before = base_.now_us();
    const uint64_t real = realtime_us();
    read_us_ = base_.now_us();
    const uint64_t width = read_us_ - before;
    if (width <= kCloseUs || width < offset_width_us_) {  // close, or the best yet
      offset_us_ = static_cast<int64_t>(before + width / 2) - static_cast<int64_t>(real);
      offset_width_us_ = width;
    }
  }
  // A frame of that read, received by the kernel at `kernel_ts_us` (real
  // time; 0: unknown, the time of the read).
  void frame(uint64_t kernel_ts_us) {
    uint64_t t = read_us_;
    if (kernel_ts_us != 0) {
      const int64_t arrival = static_cast<int64_t>(kernel_ts_us) + offset_us_;
      if (arrival < static_cast<int64_t>(t)) t = arrival > 0 ? static_cast<uint64_t>(arrival) : 0;
    }
    set(t);
  }
  // The tick. `drained`: the last read emptied the socket, so everything
  // that arrived before it began has been seen; otherwise frames still wait
  // and the time stays at the last one's.
  void tick(bool drained) {
    if (drained) set(start_us_);
  }

 private:
  static constexpr uint64_t kCloseUs = 200;
  void set(uint64_t t) { now_ = t > now_ ? t : now_; }
  const module::Clock& base_;
  uint64_t start_us_ = 0;
  uint64_t read_us_ = 0;
  int64_t offset_us_ = 0;                  // monotonic - real time
  uint64_t offset_width_us_ = UINT64_MAX;  // of the reading it came from
  uint64_t now_ = 0;
};

}  // namespace kingpin::host
