#include "app/cmd_sensors.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli_ranges.hpp"
#include "can/messages.hpp"
#include "common/exact_decimal.hpp"
#include "common/format_fixed.hpp"
#include "common/input_error.hpp"
#include "common/stop_signals.hpp"
#include "hal/clock.hpp"
#include "model/geometry_file.hpp"
#include "sensors/damper_lengths.hpp"
#include "sensors/sensor_csv.hpp"
#include "sensors/sensor_profiles.hpp"
#include "sensors/sensor_stream.hpp"
#include "sensors/stream_sinks.hpp"

namespace kingpin::host {
namespace {

constexpr double kMaxRateHz = 10000.0;
constexpr uint64_t kMaxCycles = 10000000;

struct SensorsOptions {
  std::string iface;
  std::string out;
  std::string profile = "lap";
  std::string csv;
  double rate_hz = 1000.0 / can::kSensorCycleMs;
  std::optional<double> duration_s;
  uint64_t corrupt = 0;
  uint64_t drop = 0;
  std::string stall;
  std::optional<double> stall_at_s;
  std::string log_iface = "vcan0";
  std::optional<uint64_t> seed;
  std::string epoch;
  bool fast = false;
  std::vector<std::string> dampers;  // SLOT=GEOMETRY.toml
};

std::string seconds_text(double s) { return format_g(s); }

uint64_t to_us(double s) { return static_cast<uint64_t>(std::llround(s * 1e6)); }

// The cycles to send, from a profile or the CSV.
struct Plan {
  uint64_t cycles = 0;
  CycleSource source;
  double duration_s = 0;
  std::string what;  // for the summary
};

// A profile's cycles: at k / rate for every k / rate < duration.
uint64_t profile_cycles(const SensorsOptions& o) {
  if (!(o.rate_hz > 0) || o.rate_hz > kMaxRateHz)
    throw InputError("--rate: must be above 0 and at most " + seconds_text(kMaxRateHz) + " Hz");
  const double duration = o.duration_s.value_or(10.0);
  if (!(duration > 0)) throw InputError("--duration: must be above 0 s");
  const double n = std::ceil(duration * o.rate_hz - 1e-9);
  if (!(n <= static_cast<double>(kMaxCycles)))
    throw InputError("--duration x --rate: more than " + std::to_string(kMaxCycles) + " cycles");
  return static_cast<uint64_t>(n);
}

Plan profile_plan(const SensorsOptions& o) {
  const SensorProfile profile = parse_sensor_profile(o.profile);
  const double duration = o.duration_s.value_or(10.0);
  Plan p;
  p.cycles = profile_cycles(o);
  p.duration_s = duration;
  const double rate = o.rate_hz;
  p.source = [profile, rate](uint64_t k) {
    SensorCycle c = {};
    c.time_us = to_us(static_cast<double>(k) / rate);
    // The values of the instant the log records (whole microseconds).
    const SensorSample s = profile_sample(profile, static_cast<double>(c.time_us) * 1e-6);
    const double mm[kSensorSlots] = {s.rack_mm, s.travel_mm[0], s.travel_mm[1], s.travel_mm[2],
                                     s.travel_mm[3]};
    for (int i = 0; i < kSensorSlots; ++i)
      c.raw[i] = sensor_raw(mm[i]).value_or(can::kNotAvailable);
    return c;
  };
  // Refuse values outside the signal range before sending anything.
  for (uint64_t k = 0; k < p.cycles; ++k) {
    const uint64_t t = to_us(static_cast<double>(k) / rate);
    const SensorSample s = profile_sample(profile, static_cast<double>(t) * 1e-6);
    const double mm[kSensorSlots] = {s.rack_mm, s.travel_mm[0], s.travel_mm[1], s.travel_mm[2],
                                     s.travel_mm[3]};
    for (int i = 0; i < kSensorSlots; ++i)
      if (!sensor_raw(mm[i]))
        throw InputError("--profile " + o.profile + ": " + kSlotNames[i] + " " +
                         seconds_text(mm[i]) +
                         " mm at t = " + seconds_text(static_cast<double>(t) * 1e-6) +
                         " s is outside the signal's range -327.67..327.67 mm");
  }
  std::ostringstream what;
  what << "profile " << o.profile << ", " << p.cycles << " cycles over " << seconds_text(duration)
       << " s at " << seconds_text(rate) << " Hz";
  p.what = what.str();
  return p;
}

Plan csv_plan(const SensorsOptions& o) {
  const auto rows = std::make_shared<std::vector<SensorCsvRow>>(read_sensor_csv(o.csv));
  if (o.duration_s) {
    if (!(*o.duration_s > 0)) throw InputError("--duration: must be above 0 s");
    const uint64_t end = to_us(*o.duration_s);
    size_t keep = 0;
    while (keep < rows->size() && (*rows)[keep].cycle.time_us < end) ++keep;
    if (keep == 0)
      throw InputError(o.csv + ": no row before --duration " + seconds_text(*o.duration_s) + " s");
    rows->resize(keep);
  }
  Plan p;
  p.cycles = rows->size();
  p.duration_s =
      o.duration_s ? *o.duration_s : static_cast<double>(rows->back().cycle.time_us) * 1e-6;
  p.source = [rows](uint64_t k) { return (*rows)[k].cycle; };
  p.what =
      o.csv + ", " + std::to_string(p.cycles) + " rows over " + seconds_text(p.duration_s) + " s";
  return p;
}

// What `kingpin decode` (and candump's format) can read back: 1 to 15
// printable characters without blanks (Linux's IFNAMSIZ less the NUL).
void check_log_iface(const std::string& name) {
  bool printable = !name.empty() && name.size() <= 15;
  for (const char c : name) printable = printable && c > ' ' && c < 0x7F;
  if (!printable)
    throw InputError("--log-iface '" + name +
                     "': an interface name is 1 to 15 printable characters without spaces");
}

// --damper: the slots' Travel becomes their damper's exact length change.
// Every cycle is converted once before anything is sent, so a pose out of
// reach is refused up front.
void check_dampers(const SensorsOptions& o) {
  std::string given[kSensorSlots];  // each slot's --damper, to refuse a second one
  for (const std::string& text : o.dampers) {
    const int slot = parse_damper_option(text).first;
    if (!given[slot].empty())
      throw InputError("--damper " + std::string(kSlotNames[slot]) + " is given twice (" +
                       given[slot] + " and " + text + "): one geometry per slot");
    given[slot] = text;
  }
}

void use_dampers(const SensorsOptions& o, Plan& plan) {
  auto lengths = std::make_shared<DamperLengths>();
  std::string slots;
  check_dampers(o);
  for (const std::string& text : o.dampers) {
    const auto [slot, path] = parse_damper_option(text);
    const LoadedCorner corner = load_geometry(path);
    lengths->add(slot, corner.design, corner.source);
    slots += (slots.empty() ? "" : ", ") + std::string(kSlotNames[slot]);
  }
  if (lengths->empty()) return;
  DamperLengths check = *lengths;
  for (uint64_t k = 0; k < plan.cycles; ++k) {
    SensorCycle c = plan.source(k);
    check.convert(c);
  }
  const CycleSource wheel_travel = plan.source;
  plan.source = [wheel_travel, lengths](uint64_t k) {
    SensorCycle c = wheel_travel(k);
    lengths->convert(c);
    return c;
  };
  plan.what += "; damper lengths for " + slots;
}

// --epoch's microseconds; InputError naming it otherwise.
uint64_t epoch_of(const std::string& text) {
  const auto d = parse_decimal(text);
  const auto us = d ? round_scaled(*d, 1000000, 1) : std::nullopt;
  if (!us || *us < 0 || *us >= int64_t{10000000000} * 1000000)
    throw InputError("--epoch " + text + ": expected seconds from 0 to 9999999999.999999");
  return static_cast<uint64_t>(*us);
}

// Every check that needs no file (the profile's values and --stall-at
// against the duration excepted).
void check(const SensorsOptions& o) {
  if (o.iface.empty() == o.out.empty())
    throw InputError("give exactly one of --iface IFACE and --out FILE.log");
  if (!o.out.empty()) check_log_iface(o.log_iface);
  if (!o.out.empty() && !o.epoch.empty()) (void)epoch_of(o.epoch);
  if (o.csv.empty()) {
    (void)parse_sensor_profile(o.profile);
    (void)profile_cycles(o);
  } else if (o.duration_s && !(*o.duration_s > 0)) {
    throw InputError("--duration: must be above 0 s");
  }
  if (!o.stall.empty()) (void)parse_sensor_slot(o.stall);
  check_dampers(o);
}

void run(const SensorsOptions& o) {
  check(o);
  Plan plan = o.csv.empty() ? profile_plan(o) : csv_plan(o);
  use_dampers(o, plan);

  FaultOptions faults;
  faults.corrupt = o.corrupt;
  faults.drop = o.drop;
  faults.seed = o.seed;
  if (!o.stall.empty()) {
    faults.stall_slot = parse_sensor_slot(o.stall);
    const double at = o.stall_at_s.value_or(plan.duration_s / 2.0);
    if (!(at >= 0) || at > plan.duration_s)
      throw InputError("--stall-at " + seconds_text(at) +
                       ": must lie between 0 and the duration, " + seconds_text(plan.duration_s) +
                       " s");
    faults.stall_us = to_us(at);
  }

  // SIGINT/SIGTERM stop either sink after a whole frame: the bus's last
  // frame is sent, the log's written lines are kept (and its file
  // renamed into place, not left as a temporary one).
  install_stop_signals();
  std::optional<LogSink> log;
  std::optional<BusSink> bus;
  std::string where;
  if (!o.out.empty()) {
    const uint64_t epoch_us = o.epoch.empty() ? hal::realtime_us() : epoch_of(o.epoch);
    std::vector<std::string> inputs = {o.csv};
    for (const std::string& text : o.dampers) inputs.push_back(parse_damper_option(text).second);
    log.emplace(is_standard_output(o.out) ? "" : o.out, o.log_iface, epoch_us, inputs);
    where = is_standard_output(o.out) ? "written to standard output" : "written to " + o.out;
  } else {
    bus.emplace(o.iface, o.fast);
    where = "sent on " + o.iface + (o.fast ? " (--fast)" : "");
  }

  const StreamCounts n =
      run_sensor_stream(plan.cycles, plan.source, faults,
                        [&](const StreamFrame& f) { return log ? log->write(f) : bus->write(f); });
  if (log) log->finish();

  std::ostringstream line;
  line << "kingpin sensors: " << n.written << " frames " << where << " (" << plan.what << "), "
       << n.corrupted << " corrupted, " << n.dropped << " dropped, " << n.stalled << " stalled";
  if (faults.stall_slot >= 0)
    line << " (" << kSlotNames[faults.stall_slot] << " from "
         << seconds_text(static_cast<double>(faults.stall_us) * 1e-6) << " s)";
  if (bus && bus->retries() > 0) line << ", " << bus->retries() << " send retries";
  if (stop_requested())
    line << "; interrupted after " << n.cycles << " of " << plan.cycles << " cycles";
  std::cerr << line.str() << '\n';
}

}  // namespace

void add_sensors_command(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<SensorsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sensors",
      "Simulate the ride-height (0x120-0x123) and rack (0x130) sensors: E2E-protected frames at "
      "the "
      "DBC cycle time, to a candump log or live on SocketCAN, with optional faults.");
  auto* iface =
      cmd->add_option("--iface", o->iface, "send on this SocketCAN interface, paced in real time");
  auto* out =
      cmd->add_option("--out", o->out,
                      "write a candump -l log instead (canplayer -I FILE vcan0=vcan0 replays it; "
                      "- for standard output)")
          ->transform(output_path());
  iface->excludes(out);
  auto* profile =
      cmd->add_option("--profile", o->profile,
                      "bump: all corners 30 sin(2pi 1.5 t) mm; steer: rack 15 sin(2pi 0.5 t) mm; "
                      "lap: heave, roll, pitch and steer combined (see README)")
          ->capture_default_str();
  auto* csv =
      cmd->add_option("--csv", o->csv,
                      "your own time series: header time_s,fl_mm,fr_mm,rl_mm,rr_mm,rack_mm, one "
                      "frame set per row at its time (an empty value: not available)");
  csv->excludes(profile);
  cmd->add_option("--rate", o->rate_hz, "cycles per second (the DBC's 10 ms: 100)")
      ->capture_default_str()
      ->excludes(csv);
  cmd->add_option("--duration", o->duration_s,
                  "seconds to run (default 10 for a profile, a CSV's last time)");
  cmd->add_option("--corrupt", o->corrupt, "N frames with a bad CRC, spread evenly")
      ->check(not_negative());
  cmd->add_option("--drop", o->drop,
                  "N frames not sent (their alive counters still advance), spread evenly")
      ->check(not_negative());
  auto* stall =
      cmd->add_option("--stall", o->stall, "FL, FR, RL, RR or RACK: that sensor stops sending");
  cmd->add_option("--stall-at", o->stall_at_s,
                  "seconds from the start of the stall (default half the duration)")
      ->needs(stall);
  cmd->add_option("--log-iface", o->log_iface, "interface name written in the log")
      ->capture_default_str()
      ->needs(out);
  cmd->add_option(
         "--epoch", o->epoch,
         "timestamp of the first cycle in the log, seconds (default: the real time at start)")
      ->needs(out);
  cmd->add_option("--seed", o->seed,
                  "place each fault at a pseudo-random frame of its even share of the run "
                  "(reproducible for N) instead of near the share's middle")
      ->check(not_negative());
  cmd->add_flag("--fast", o->fast, "send as fast as possible, without pacing")->needs(iface);
  cmd->add_option("--damper", o->dampers,
                  "SLOT=GEOMETRY.toml (repeatable, once per slot): that corner's Travel signal "
                  "carries its damper's "
                  "length change from design (longer +, 0.01 mm), from the exact engine at the "
                  "profile's wheel travel and rack (mirrored for FR, RR), for a module configured "
                  "with [sensor] kind = \"damper\"");
  cmd->footer(
      "Each cycle sends the rack first, then FL, FR, RL, RR. A summary line goes to standard "
      "error.\n"
      "Exit status: 0 done (or stopped by SIGINT/SIGTERM), 1 a bus or write failure, 2 bad options "
      "or CSV.");
  cmd->callback([o, mode] {
    if (mode == CommandMode::run)
      run(*o);
    else
      check(*o);
  });
}

}  // namespace kingpin::host
