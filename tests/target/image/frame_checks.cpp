#include "frame_checks.hpp"

#include "../text_line.hpp"
#include "can/e2e.hpp"
#include "can/messages.hpp"
#include "module/module.hpp"
#include "platform.hpp"

namespace image {
namespace {

using kingpin::can::CanFrame;

constexpr int32_t kTravelLimitRaw = 6000;  // +-60 mm, the [tables] domain
constexpr int32_t kRackLimitRaw = 2000;    // +-20 mm
constexpr uint32_t kFreshMs = kingpin::module::kFreshUs / 1000;
constexpr uint32_t kSilentRepeatMs = kingpin::module::kSilentRepeatUs / 1000;
// examples/fs_front.toml: static_camber = -1.0, static_toe = 0.0; the DBC
// scales camber by 0.001 deg and toe by 0.002 deg.
constexpr int32_t kDesignCamberRaw = -1000;
constexpr int32_t kDesignToeRaw = 0;

int32_t abs32(int32_t v) { return v < 0 ? -v : v; }
bool bit(const CanFrame& f, int n) { return ((f.data[n / 8] >> (n % 8)) & 1) != 0; }
int32_t int16_at(const CanFrame& f, int byte) {
  return static_cast<int16_t>(static_cast<uint16_t>(f.data[byte] | f.data[byte + 1] << 8));
}
bool is_front(int corner) { return corner < 2; }

}  // namespace

void FrameChecks::fail(uint32_t ms, const char* what) {
  ++failures_;
  if (failures_ <= 20) target_text::Line(note) << "check failed at " << ms << " ms: " << what;
}

bool FrameChecks::rack_stale(uint32_t ms) const {
  return !rack_seen_ || ms - last_rack_ms_ > kFreshMs;
}

void FrameChecks::check_e2e(uint32_t ms, const CanFrame& f) {
  if (f.dlc != 8 || f.id >= 0x800) return fail(ms, "a sent frame is not an 8-byte standard frame");
  if (!kingpin::can::e2e_crc_ok(f)) fail(ms, "a sent frame's CRC does not match");
  const uint8_t counter = static_cast<uint8_t>(f.data[6] & 0xFu);
  if (counter_seen_[f.id] && counter != next_counter_[f.id])
    fail(ms, "a sent frame's alive counter did not advance by one");
  counter_seen_[f.id] = true;
  next_counter_[f.id] = static_cast<uint8_t>((counter + 1) & 0xFu);
}

// Alignment then SteeringAxis of `corner`, with the expected flags.
void FrameChecks::check_pair(uint32_t ms, int corner, const CanFrame* sent, int n, const Flags& e) {
  if (n != 2) return fail(ms, "an answer is not exactly two frames");
  const CanFrame& a = sent[0];
  const CanFrame& s = sent[1];
  if (a.id != kingpin::can::kAlignmentId + static_cast<uint32_t>(corner) ||
      s.id != kingpin::can::kSteeringAxisId + static_cast<uint32_t>(corner))
    return fail(ms, "an answer is not Alignment then SteeringAxis of its corner");
  // Valid 52, SensorFault 53, Clamped 54, RackStale 55 (Alignment); Valid 52 (SteeringAxis).
  if (bit(a, 52) != e.valid || bit(s, 52) != e.valid) fail(ms, "Valid is wrong");
  if (bit(a, 53) != e.sensor_fault) fail(ms, "SensorFault is wrong");
  if (bit(a, 54) != e.clamped) fail(ms, "Clamped is wrong");
  if (bit(a, 55) != e.rack_stale) fail(ms, "RackStale is wrong");
  if (ms >= kDesignFromMs && e.valid) {
    if (abs32(int16_at(a, 0) - kDesignCamberRaw) > 1)
      fail(ms, "camber at design is not -1.000 deg");
    if (abs32(int16_at(a, 2) - kDesignToeRaw) > 1) fail(ms, "toe at design is not 0.000 deg");
    ++design_checked_;
  }
}

void FrameChecks::after_frame(uint32_t ms, const Scripted& s, const CanFrame* sent, int n) {
  for (int i = 0; i < n; ++i) check_e2e(ms, sent[i]);
  const int corner = static_cast<int>(s.frame.id - kingpin::can::kRideHeightId);
  switch (s.fate) {
    case Fate::rack:
      rack_seen_ = true;
      last_rack_ms_ = ms;
      last_rack_raw_ = s.raw;
      if (n != 0) fail(ms, "a rack frame was answered");
      break;
    case Fate::rejected:
    case Fate::ignored:
      if (n != 0) fail(ms, "a refused frame was answered");
      break;
    case Fate::answered:
    case Fate::answered_fault: {
      heard_[corner] = true;
      last_heard_ms_[corner] = ms;
      const bool stale = is_front(corner) && rack_stale(ms);
      const bool ok = s.fate == Fate::answered;
      const bool clamped = abs32(s.raw) > kTravelLimitRaw ||
                           (is_front(corner) && abs32(last_rack_raw_) > kRackLimitRaw);
      check_pair(ms, corner, sent, n, {ok && !stale, !ok, ok && clamped, stale});
      break;
    }
  }
}

// A corner not heard from is reported invalid at once and then every
// kSilentRepeatMs: from the first tick when it was never heard, or from the
// first tick more than kFreshMs after its last frame.
bool FrameChecks::silent_due(int corner, uint32_t ms) const {
  if (!heard_[corner]) return ms % kSilentRepeatMs == 0;
  if (ms - last_heard_ms_[corner] <= kFreshMs) return false;
  const uint32_t first = (last_heard_ms_[corner] + kFreshMs) / kTickMs * kTickMs + kTickMs;
  return (ms - first) % kSilentRepeatMs == 0;
}

void FrameChecks::after_tick(uint32_t ms, const CanFrame* sent, int n) {
  for (int i = 0; i < n; ++i) check_e2e(ms, sent[i]);
  int expected = 0;
  for (int c = 0; c < 4; ++c) expected += silent_due(c, ms) ? 2 : 0;
  const bool status_due = ms % kingpin::can::kModuleStatusCycleMs == 0;
  if (n != expected + (status_due ? 1 : 0))
    return fail(ms, "a tick sent the wrong number of frames");
  int at = 0;
  for (int c = 0; c < 4; ++c) {
    if (!silent_due(c, ms)) continue;
    check_pair(ms, c, sent + at, 2, {false, true, false, is_front(c) && rack_stale(ms)});
    at += 2;
    ++silent_checked_;
  }
  if (status_due && sent[n - 1].id != kingpin::can::kModuleStatusId)
    fail(ms, "a tick's last frame is not ModuleStatus");
}

}  // namespace image
