// The image's self-checks on what its module sends, from the module's
// documented behaviour and the script's design (not from the module's own
// numbers): which frames answer which input, their flags, their E2E
// protection, and the design-position values of examples/fs_front.toml.
// Payload fields are decoded by hand from dbc/kingpin.dbc's layout.
#pragma once

#include <stdint.h>

#include "can/can_frame.hpp"
#include "sensor_script.hpp"

namespace image {

class FrameChecks {
 public:
  // The module handled scripted frame `s` at `ms` and sent `sent[0..n)`.
  void after_frame(uint32_t ms, const Scripted& s, const kingpin::can::CanFrame* sent, int n);
  // The module ticked at `ms` and sent `sent[0..n)`.
  void after_tick(uint32_t ms, const kingpin::can::CanFrame* sent, int n);

  int failures() const { return failures_; }
  uint32_t design_frames_checked() const { return design_checked_; }
  uint32_t silent_frames_checked() const { return silent_checked_; }

 private:
  struct Flags {
    bool valid, sensor_fault, clamped, rack_stale;
  };
  void fail(uint32_t ms, const char* what);
  void check_e2e(uint32_t ms, const kingpin::can::CanFrame& f);
  void check_pair(uint32_t ms, int corner, const kingpin::can::CanFrame* sent, int n,
                  const Flags& expected);
  bool rack_stale(uint32_t ms) const;

  bool rack_seen_ = false;
  uint32_t last_rack_ms_ = 0;
  int32_t last_rack_raw_ = 0;
  bool silent_due(int corner, uint32_t ms) const;

  bool heard_[4] = {};              // a ride-height frame accepted since start
  uint32_t last_heard_ms_[4] = {};  // the last one
  bool counter_seen_[0x800] = {};
  uint8_t next_counter_[0x800] = {};
  int failures_ = 0;
  uint32_t design_checked_ = 0;
  uint32_t silent_checked_ = 0;
};

}  // namespace image
