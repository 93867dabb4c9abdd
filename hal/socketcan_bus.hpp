// CanBus over a Linux CAN_RAW socket: kernel filters for the IDs we want,
// batched non-blocking receive (recvmmsg) with kernel timestamps and the
// socket's drop counter (SO_RXQ_OVFL), a large receive buffer, and
// survival of the interface going down (ENETDOWN: the socket stays bound)
// or away (ENODEV: closed, and reopened when the interface returns).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"

namespace kingpin::hal {

struct IdFilter {
  uint32_t id;
  uint32_t mask;  // 11-bit mask; only standard data frames ever match
};

class SocketCanBus final : public CanBus {
 public:
  // Opens at once if the interface exists; throws std::runtime_error when
  // CAN_RAW sockets are not available at all (no kernel support).
  SocketCanBus(std::string interface, std::vector<IdFilter> filters, bool receive_errors,
               int receive_buffer_bytes);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  RxBatch receive(RxFrame* out, size_t max) override;
  BusStatus send(const can::CanFrame& frame) override;
  size_t send_batch(const can::CanFrame* frames, size_t count, BusStatus& status) override;
  bool wait_readable(int timeout_ms) override;
  uint64_t kernel_drops() const override { return drops_base_ + drops_now_; }
  std::string last_error() const override { return last_error_; }

  bool is_open() const { return fd_ >= 0; }
  // Bytes the kernel granted for the receive buffer.
  int receive_buffer() const { return granted_buffer_; }

 private:
  bool open();
  void close();
  BusStatus status_of(int err, const char* what);

  std::string interface_;
  std::vector<IdFilter> filters_;
  bool receive_errors_;
  int buffer_bytes_;
  int granted_buffer_ = 0;
  int fd_ = -1;
  uint64_t drops_base_ = 0;  // drops of sockets closed before
  uint64_t drops_now_ = 0;   // this socket's counter
  std::string last_error_;
};

}  // namespace kingpin::hal
