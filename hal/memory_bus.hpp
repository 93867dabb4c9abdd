// An in-memory CanBus for tests: frames and statuses queued by the test
// come out of receive(); sends are recorded, and scripted failures
// (ENOBUFS, the interface down or gone) come out of send().
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"

namespace kingpin::hal {

class MemoryBus final : public CanBus {
 public:
  // What receive() yields next: a frame, or a status (no frame).
  void push(const RxFrame& frame);
  void push_status(BusStatus status);
  // The next `count` sends fail with `status` (not recorded).
  void fail_sends(BusStatus status, int count);
  // Sends succeed again: scripted failures not yet used are forgotten.
  void clear_send_failures() { send_failures_.clear(); }
  void add_kernel_drops(uint64_t n) { drops_ += n; }
  // Called as receive() starts: the test's clocks may move on, as time
  // passes while the kernel hands over frames that reach it meanwhile.
  void on_receive(std::function<void()> hook) { on_receive_ = std::move(hook); }

  RxBatch receive(RxFrame* out, size_t max) override;
  BusStatus send(const can::CanFrame& frame) override;
  bool wait_readable(int timeout_ms) override;
  uint64_t kernel_drops() const override { return drops_; }
  std::string last_error() const override { return last_error_; }

  const std::vector<can::CanFrame>& sent() const { return sent_; }
  int send_attempts() const { return attempts_; }
  int waits() const { return waits_; }
  int last_wait_ms() const { return last_wait_ms_; }  // -1: no wait yet

 private:
  struct Item {
    bool is_status;
    BusStatus status;
    RxFrame frame;
  };
  std::deque<Item> inbox_;
  std::deque<BusStatus> send_failures_;
  std::vector<can::CanFrame> sent_;
  uint64_t drops_ = 0;
  int attempts_ = 0;
  int waits_ = 0;
  int last_wait_ms_ = -1;
  std::string last_error_;
  std::function<void()> on_receive_;
};

}  // namespace kingpin::hal
