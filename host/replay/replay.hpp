// `kingpin replay`'s engine: the core's module run offline over a logged
// sensor stream. The module's clock is the log's time: before each frame
// the module ticks every 10 ms of log time since the last tick (so
// timeouts and the 10 Hz frames of silent corners fall where they would
// live), the frame goes to on_frame() at its timestamp, and the module
// ticks once more, as the bridge does after each receive. A gap in the log
// longer than kGapTickedUs is one silence: the module is ticked through its
// first kGapTickedUs (the corners time out once and report at 10 Hz), then
// its clock jumps to the next frame (where each silent corner reports once
// more), so a day-long gap is a few rows, not millions. Extended frames
// are not offered (the bridge's kernel filter passes standard ones only).
// Every Alignment_xx / SteeringAxis_xx pair the module sends is one row;
// with the car's geometry (--car) the row also carries the corner's last
// RoadCamber_xx and the last BodyAttitude the module sent before it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "calibration/module_setup.hpp"
#include "can/can_frame.hpp"
#include "canlog/candump_log.hpp"
#include "module/module.hpp"

namespace kingpin::host {

// Of a longer gap in the log, the span ticked every 10 ms (log time).
inline constexpr uint64_t kGapTickedUs = 1000000;

struct ReplayRow {
  uint64_t time_us;         // log time of the frame (or tick) that made the module send
  int corner;               // 0..3: FL, FR, RL, RR
  can::CanFrame alignment;  // as the module sent them
  can::CanFrame steering;
  bool road_columns = false;              // the module has the car's geometry
  std::optional<can::CanFrame> road;      // the corner's last RoadCamber_xx
  std::optional<can::CanFrame> attitude;  // the last BodyAttitude
};

// The CSV of rows: the header, and a row's values decoded from its frames
// (exact decimals at the DBC's resolution, flags 0/1).
extern const char* const kReplayHeader;  // timestamp,corner,camber_deg,...,rack_stale
// With the car's geometry, after those: camber to the road and the body's
// attitude (empty before the module's first road frames).
extern const char* const
    kReplayRoadHeader;  // ,road_camber_deg,road_valid,road_clamped,roll_deg,pitch_deg,warp_deg
std::string replay_csv_row(const ReplayRow& row);

struct ReplayDecoded {  // a row's values as numbers, for plots and tests
  double camber_deg, toe_deg, caster_deg, kpi_deg, scrub_mm, trail_mm;
  bool valid, sensor_fault, clamped, rack_stale;
};
ReplayDecoded decode_replay_row(const ReplayRow& row);

class Replayer final : public module::FrameSink, public module::Clock {
 public:
  Replayer(const ModuleTables& tables, std::function<void(const ReplayRow&)> on_row);

  // Feeds one logged frame; false (nothing done) when its time is earlier
  // than the previous frame's.
  bool feed(const LogFrame& f);

  const module::Counters& counters() const { return module_.counters(); }
  uint64_t frames() const { return frames_; }
  uint64_t extended_frames() const { return extended_; }  // and remote, error, CAN FD
  uint64_t long_gaps() const { return long_gaps_; }       // gaps ticked for kGapTickedUs only
  uint64_t rows(int corner) const { return rows_[static_cast<size_t>(corner)]; }
  bool has_status() const { return has_status_; }
  uint8_t last_state() const { return last_state_; }  // ModuleStatus.State of the last status frame

  // module::FrameSink and module::Clock, for the module.
  bool send(const can::CanFrame& frame) override;
  uint64_t now_us() const override { return now_us_; }

 private:
  void tick_at(uint64_t t);

  module::Module module_;
  std::function<void(const ReplayRow&)> on_row_;
  uint64_t now_us_ = 0;
  uint64_t next_tick_us_ = 0;
  bool started_ = false;
  uint64_t frames_ = 0;
  uint64_t extended_ = 0;
  uint64_t long_gaps_ = 0;
  std::array<bool, 4> pending_ = {};
  std::array<can::CanFrame, 4> alignment_ = {};
  bool road_columns_ = false;
  std::array<std::optional<can::CanFrame>, 4> road_ = {};
  std::optional<can::CanFrame> attitude_;
  std::array<uint64_t, 4> rows_ = {};
  bool has_status_ = false;
  uint8_t last_state_ = 0;
};

}  // namespace kingpin::host
