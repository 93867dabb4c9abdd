#include "support/fake_bus.hpp"

#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/fixed_convert.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/solver.hpp"
#include "model/geometry_file.hpp"
#include "module/configure.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

namespace fake_bus {

bool RecordingSink::send(const CanFrame& frame) {
  if (refuse) {
    ++refused;
    return false;
  }
  frames.push_back(frame);
  return true;
}

size_t RecordingSink::count(uint32_t id) const {
  size_t n = 0;
  for (const CanFrame& f : frames) n += f.id == id ? 1u : 0u;
  return n;
}

std::vector<CanFrame> RecordingSink::with_id(uint32_t id) const {
  std::vector<CanFrame> out;
  for (const CanFrame& f : frames)
    if (f.id == id) out.push_back(f);
  return out;
}

uint32_t ref_get(const uint8_t (&data)[8], int start, int length) {
  uint32_t v = 0;
  for (int k = 0; k < length; ++k) {
    const int bit = start + k;
    const unsigned byte = data[bit / 8];
    if (((byte >> (bit % 8)) & 1u) != 0) v |= uint32_t{1} << k;
  }
  return v;
}

int32_t ref_get_signed(const uint8_t (&data)[8], int start, int length) {
  const int64_t v = ref_get(data, start, length);
  const int64_t half = int64_t{1} << (length - 1);
  return static_cast<int32_t>(v >= half ? v - 2 * half : v);
}

void ref_put(uint8_t (&data)[8], int start, int length, uint32_t value) {
  for (int k = 0; k < length; ++k) {
    const int bit = start + k;
    const unsigned mask = 1u << (bit % 8);
    const unsigned byte = data[bit / 8];
    data[bit / 8] = static_cast<uint8_t>(((value >> k) & 1u) != 0 ? byte | mask : byte & ~mask);
  }
}

namespace {

struct CrcTable {
  uint8_t t[256];
  CrcTable() {
    for (unsigned i = 0; i < 256; ++i) {
      unsigned r = i;
      for (int b = 0; b < 8; ++b)
        r = (r & 0x80u) != 0 ? ((r << 1) ^ 0x1Du) & 0xFFu : (r << 1) & 0xFFu;
      t[i] = static_cast<uint8_t>(r);
    }
  }
};

}  // namespace

uint8_t ref_crc8(const uint8_t* bytes, size_t count) {
  static const CrcTable table;
  unsigned r = 0xFF;
  for (size_t i = 0; i < count; ++i) r = table.t[(r ^ bytes[i]) & 0xFFu];
  return static_cast<uint8_t>(r ^ 0xFFu);
}

uint8_t ref_e2e_crc(uint32_t id, const uint8_t (&data)[8]) {
  uint8_t b[9];
  b[0] = static_cast<uint8_t>(id & 0xFFu);
  b[1] = static_cast<uint8_t>((id >> 8) & 0xFFu);
  for (int i = 0; i < 7; ++i) b[2 + i] = data[i];
  return ref_crc8(b, sizeof b);
}

bool ref_e2e_ok(const CanFrame& f) { return f.data[7] == ref_e2e_crc(f.id, f.data); }

uint8_t ref_counter(const CanFrame& f) { return static_cast<uint8_t>(ref_get(f.data, 48, 4)); }

CanFrame ref_sensor_frame(uint32_t id, int32_t raw, uint8_t status, uint8_t counter) {
  CanFrame f = {id, 8, {0, 0, 0, 0, 0, 0, 0, 0}};
  ref_put(f.data, 0, 16, static_cast<uint32_t>(raw));
  ref_put(f.data, 16, 8, status);
  ref_put(f.data, 48, 4, counter);
  f.data[7] = ref_e2e_crc(id, f.data);
  return f;
}

AlignmentMsg decode_alignment(const CanFrame& f) {
  AlignmentMsg m = {};
  m.camber_raw = ref_get_signed(f.data, 0, 16);
  m.toe_raw = ref_get_signed(f.data, 16, 16);
  m.caster_raw = ref_get_signed(f.data, 32, 16);
  m.camber_deg = m.camber_raw * 0.001;
  m.toe_deg = m.toe_raw * 0.002;
  m.caster_deg = m.caster_raw * 0.001;
  m.counter = static_cast<uint8_t>(ref_get(f.data, 48, 4));
  m.valid = ref_get(f.data, 52, 1) != 0;
  m.sensor_fault = ref_get(f.data, 53, 1) != 0;
  m.clamped = ref_get(f.data, 54, 1) != 0;
  m.rack_stale = ref_get(f.data, 55, 1) != 0;
  return m;
}

SteeringMsg decode_steering(const CanFrame& f) {
  SteeringMsg m = {};
  m.kpi_raw = ref_get_signed(f.data, 0, 16);
  m.scrub_raw = ref_get_signed(f.data, 16, 16);
  m.trail_raw = ref_get_signed(f.data, 32, 16);
  m.kpi_deg = m.kpi_raw * 0.001;
  m.scrub_mm = m.scrub_raw * 0.01;
  m.trail_mm = m.trail_raw * 0.01;
  m.counter = static_cast<uint8_t>(ref_get(f.data, 48, 4));
  m.valid = ref_get(f.data, 52, 1) != 0;
  return m;
}

StatusMsg decode_status(const CanFrame& f) {
  StatusMsg m = {};
  m.crc_errors = static_cast<uint8_t>(ref_get(f.data, 0, 8));
  m.counter_errors = static_cast<uint8_t>(ref_get(f.data, 8, 8));
  m.timeouts = static_cast<uint8_t>(ref_get(f.data, 16, 8));
  m.dropped = static_cast<uint8_t>(ref_get(f.data, 24, 8));
  m.geometry_id = static_cast<uint16_t>(ref_get(f.data, 32, 16));
  m.counter = static_cast<uint8_t>(ref_get(f.data, 48, 4));
  m.state = static_cast<uint8_t>(ref_get(f.data, 52, 4));
  return m;
}

namespace {

using kingpin::host::to_fixed;

bool build(const kingpin::host::LoadedCorner& g, bool steered, kingpin::tables::CornerTables& out) {
  kingpin::tables::Domain d = {};
  d.travel_min = to_fixed(g.design.table_travel->min);
  d.travel_max = to_fixed(g.design.table_travel->max);
  if (steered) {
    d.rack_min = to_fixed(g.design.table_rack->min);
    d.rack_max = to_fixed(g.design.table_rack->max);
  }
  d.steered = steered;
  const kingpin::module::ConfigureResult r =
      kingpin::module::configure(to_fixed(g.design.geometry), d, out);
  return r.status == kingpin::module::ConfigureStatus::ok;
}

FsSetup g_setup;  // static storage: no heap, nothing for the leak detector
bool g_built = false;
bool g_ok = false;

}  // namespace

const FsSetup& fs_setup() {
  if (!g_built) {
    g_built = true;
    const kingpin::host::LoadedCorner front =
        kingpin::host::load_geometry(fixed_helpers::example_path("fs_front.toml"));
    const kingpin::host::LoadedCorner rear =
        kingpin::host::load_geometry(fixed_helpers::example_path("fs_rear.toml"));
    g_ok = front.design.table_travel.has_value() && front.design.table_rack.has_value() &&
           front.design.steered && rear.design.table_travel.has_value() && !rear.design.steered &&
           build(front, true, g_setup.front) && build(rear, false, g_setup.rear);
    g_setup.front_linkage = kingpin::host::build_linkage(front);
    g_setup.rear_linkage = kingpin::host::build_linkage(rear);
    g_setup.travel_min = front.design.table_travel->min;
    g_setup.travel_max = front.design.table_travel->max;
    g_setup.rack_min = front.design.table_rack->min;
    g_setup.rack_max = front.design.table_rack->max;
    g_setup.rear_travel_min = rear.design.table_travel->min;
    g_setup.rear_travel_max = rear.design.table_travel->max;
    g_setup.geometry_id =
        kingpin::module::tables_id(g_setup.rear, kingpin::module::tables_id(g_setup.front));
  }
  if (!g_ok) FAIL("fs_front.toml / fs_rear.toml did not configure");
  return g_setup;
}

Exact exact(const kingpin::Linkage<double>& k, double travel, double rack) {
  kingpin::Pose<double> pose = kingpin::design_pose(k);
  const kingpin::Target<double> to = {travel, rack};
  const kingpin::SolveReport<double> report =
      kingpin::march(k, pose, kingpin::Target<double>{0.0, 0.0}, to);
  if (report.status != kingpin::SolveStatus::ok) FAIL("double engine did not solve");
  const kingpin::Alignment<double> a = kingpin::alignment(k, pose);
  return {a.camber_deg, a.toe_deg, a.caster_deg, a.kpi_deg, a.scrub_mm, a.trail_mm};
}

int32_t raw_mm(double mm) { return static_cast<int32_t>(std::lround(mm * 100.0)); }

void Rig::configure_all() {
  const FsSetup& s = fs_setup();
  module.set_corner(Corner::fl, &s.front);
  module.set_corner(Corner::fr, &s.front);
  module.set_corner(Corner::rl, &s.rear);
  module.set_corner(Corner::rr, &s.rear);
  module.set_geometry_id(s.geometry_id);
}

void Rig::sensor(uint32_t id, int32_t raw, uint8_t status) {
  uint8_t& c = next_counter(id);
  const CanFrame f = ref_sensor_frame(id, raw, status, c);
  c = static_cast<uint8_t>((c + 1) & 0x0Fu);
  module.on_frame(f);
}

void Rig::run_ms(uint64_t ms, uint64_t step_ms) {
  for (uint64_t t = 0; t < ms; t += step_ms) {
    clock.advance_ms(step_ms);
    module.tick();
  }
}

}  // namespace fake_bus
