// Where `kingpin sensors` sends its frames: a candump -l log, or a live
// SocketCAN interface paced in real time. Both stop, after a whole frame,
// once SIGINT or SIGTERM has arrived (common/stop_signals.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/output_file.hpp"
#include "hal/socketcan_bus.hpp"
#include "sensors/sensor_stream.hpp"

namespace kingpin::host {

class LogSink {
 public:
  // Into `path` ("" for standard output), each line stamped `epoch_us` +
  // the frame's time and named `iface`; `inputs`: every file the command
  // read, which the log must not be written over (InputError).
  LogSink(const std::string& path, const std::string& iface, uint64_t epoch_us,
          const std::vector<std::string>& inputs);
  // False once asked to stop, or when the write failed.
  bool write(const StreamFrame& f);
  // Commits the file (OutputError if any write failed).
  void finish();

 private:
  std::string iface_;
  uint64_t epoch_us_;
  std::optional<OutputFile> file_;
};

class BusSink {
 public:
  // std::runtime_error when `iface` cannot be opened.
  BusSink(const std::string& iface, bool fast);
  // Sends at the frame's time after the first frame's (at once when
  // `fast`), retrying every 100 us while the kernel's queue is full;
  // false once asked to stop; std::runtime_error on a bus error or a queue
  // still full after 1 s.
  bool write(const StreamFrame& f);
  uint64_t retries() const { return retries_; }

 private:
  std::string iface_;
  bool fast_;
  hal::SocketCanBus bus_;
  bool started_ = false;
  uint64_t start_us_ = 0;
  uint64_t first_us_ = 0;
  uint64_t retries_ = 0;
  uint64_t sent_ = 0;
};

}  // namespace kingpin::host
