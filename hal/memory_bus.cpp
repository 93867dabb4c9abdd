#include "hal/memory_bus.hpp"

namespace kingpin::hal {

void MemoryBus::push(const RxFrame& frame) { inbox_.push_back({false, BusStatus::ok, frame}); }

void MemoryBus::push_status(BusStatus status) { inbox_.push_back({true, status, RxFrame{}}); }

void MemoryBus::fail_sends(BusStatus status, int count) {
  for (int i = 0; i < count; ++i) send_failures_.push_back(status);
}

RxBatch MemoryBus::receive(RxFrame* out, size_t max) {
  if (on_receive_) on_receive_();
  if (!inbox_.empty() && inbox_.front().is_status) {
    const BusStatus s = inbox_.front().status;
    inbox_.pop_front();
    last_error_ = "memory bus: scripted status";
    return {s, 0};
  }
  size_t n = 0;
  while (n < max && !inbox_.empty() && !inbox_.front().is_status) {
    out[n++] = inbox_.front().frame;
    inbox_.pop_front();
  }
  return {n == 0 ? BusStatus::would_block : BusStatus::ok, n};
}

BusStatus MemoryBus::send(const can::CanFrame& frame) {
  ++attempts_;
  if (!send_failures_.empty()) {
    const BusStatus s = send_failures_.front();
    send_failures_.pop_front();
    return s;
  }
  sent_.push_back(frame);
  return BusStatus::ok;
}

bool MemoryBus::wait_readable(int timeout_ms) {
  ++waits_;
  last_wait_ms_ = timeout_ms;
  return !inbox_.empty();
}

}  // namespace kingpin::hal
