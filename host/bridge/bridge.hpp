// The bridge's loop body, bus-agnostic: frames from a CanBus into the core's
// module, the module's frames back out through a bounded send queue that
// never blocks the receive path, and the counters and latencies reported.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <ostream>
#include <string>

#include "bridge/bus_clock.hpp"
#include "bridge/latency_histogram.hpp"
#include "hal/can_bus.hpp"
#include "module/module.hpp"

namespace kingpin::host {

struct BridgeStats {
  uint64_t rx = 0;              // frames received from the bus
  uint64_t used = 0;            // accepted by the module
  uint64_t rejected = 0;        // refused by the module, or not data frames for it
  uint64_t dropped_kernel = 0;  // dropped by the kernel before we read them
  uint64_t tx = 0;              // frames sent
  uint64_t tx_errors = 0;       // failed send attempts (ENOBUFS retries included)
                                // and frames discarded (queue full, link down)
  uint64_t error_frames = 0;    // CAN error frames among rx (counted in rejected)
  uint64_t turns = 0;           // steps: each waits for the bus at most its timeout, so
                                // an idle bridge takes about one per 10 ms, never a spin
  LatencyHistogram latency;     // kernel receive of a RideHeight frame -> its answers sent
};

class Bridge final : public module::FrameSink {
 public:
  // `realtime_us` reads the clock the kernel's receive timestamps use;
  // `report` receives one-line notices (link down, back, ...).
  Bridge(hal::CanBus& bus, const module::Clock& clock, std::function<uint64_t()> realtime_us,
         std::function<void(const std::string&)> report);

  module::Module& module() { return module_; }

  // One turn: wait at most `max_wait_ms` for input (less while frames wait
  // to be sent), take what has arrived (bounded), tick the module, send.
  void step(int max_wait_ms);

  const BridgeStats& stats();
  std::string summary_line();
  void write_json(std::ostream& out);

  // module::FrameSink: queue a frame; false when the queue is full.
  bool send(const can::CanFrame& frame) override;

 private:
  static constexpr size_t kMaxQueue = 4096;
  static constexpr int kMaxBatchesPerStep = 64;  // 64 x 64 frames, then tick and send
  static constexpr int kRetryMs = 1;             // while frames wait (ENOBUFS)

  struct Pending {
    can::CanFrame frame;
    uint64_t rx_ts_us;  // the last answer to a frame: that frame's receive time; else 0
  };

  // Reads up to kMaxBatchesPerStep batches; true when the socket was emptied.
  bool receive_all();
  void flush();
  void link_problem(hal::BusStatus status);
  void link_ok();

  hal::CanBus& bus_;
  BusClock clock_;  // the module's time: when frames reached the bus
  module::Module module_;
  std::function<uint64_t()> realtime_us_;
  std::function<void(const std::string&)> report_;
  std::deque<Pending> queue_;
  uint64_t foreign_ = 0;
  bool link_bad_ = false;
  hal::BusStatus link_status_ = hal::BusStatus::ok;  // what was reported, while link_bad_
  bool send_blocked_ = false;  // ENOBUFS this turn: no more attempts until the next
  BridgeStats stats_;
};

}  // namespace kingpin::host
