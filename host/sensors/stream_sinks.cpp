#include "sensors/stream_sinks.hpp"

#include <errno.h>
#include <time.h>

#include <cstring>
#include <stdexcept>

#include "canlog/candump_log.hpp"
#include "common/stop_signals.hpp"
#include "hal/clock.hpp"

namespace kingpin::host {
namespace {

constexpr uint64_t kRetryUs = 100;           // between sends refused with ENOBUFS/EAGAIN
constexpr uint64_t kMaxBlockedUs = 1000000;  // then give up

timespec timespec_of(uint64_t us) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(us / 1000000u);
  ts.tv_nsec = static_cast<long>((us % 1000000u) * 1000u);
  return ts;
}

// Sleeps until `deadline_us` of CLOCK_MONOTONIC; false when a signal asks to stop.
bool sleep_until(uint64_t deadline_us) {
  const timespec ts = timespec_of(deadline_us);
  for (;;) {
    const int r = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (stop_requested()) return false;
    if (r == 0) return true;
    if (r != EINTR)
      throw std::runtime_error(std::string("clock_nanosleep failed: ") + std::strerror(r));
  }
}

}  // namespace

LogSink::LogSink(const std::string& path, const std::string& iface, uint64_t epoch_us,
                 const std::vector<std::string>& inputs)
    : iface_(iface), epoch_us_(epoch_us) {
  if (!path.empty()) file_.emplace(path, "--out", inputs);
}

bool LogSink::write(const StreamFrame& f) {
  if (stop_requested()) return false;
  std::ostream& out = file_ ? file_->stream() : standard_output();
  out << format_log_line(epoch_us_ + f.time_us, iface_, f.frame) << '\n';
  return static_cast<bool>(out);
}

void LogSink::finish() {
  if (file_) file_->commit();
}

BusSink::BusSink(const std::string& iface, bool fast)
    : iface_(iface),
      fast_(fast),
      bus_(iface, {}, /*receive_errors=*/false, /*receive_buffer_bytes=*/4096) {
  if (!bus_.is_open()) throw std::runtime_error(bus_.last_error());
}

bool BusSink::write(const StreamFrame& f) {
  if (!started_) {
    started_ = true;
    start_us_ = hal::monotonic_us();
    first_us_ = f.time_us;
  }
  if (!fast_ && !sleep_until(start_us_ + (f.time_us - first_us_))) return false;
  uint64_t blocked_since = 0;
  for (;;) {
    const hal::BusStatus s = bus_.send(f.frame);
    if (s == hal::BusStatus::ok) {
      ++sent_;
      return true;
    }
    if (s != hal::BusStatus::would_block)
      throw std::runtime_error(bus_.last_error() + " (after " + std::to_string(sent_) + " frames)");
    ++retries_;
    const uint64_t now = hal::monotonic_us();
    if (blocked_since == 0) blocked_since = now;
    if (now - blocked_since > kMaxBlockedUs)
      throw std::runtime_error(iface_ + ": send queue still full after " +
                               std::to_string(kMaxBlockedUs / 1000) + " ms");
    if (!sleep_until(now + kRetryUs)) return false;
  }
}

}  // namespace kingpin::host
