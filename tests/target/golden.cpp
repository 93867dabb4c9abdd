#include "golden.hpp"

#include "default_geometry.hpp"
#include "text_line.hpp"

#include <stdint.h>

#include "can/messages.hpp"
#include "fixed/fixed_math.hpp"
#include "kinematics/characteristics.hpp"
#include "kinematics/make_linkage.hpp"
#include "kinematics/solver.hpp"
#include "module/configure.hpp"
#include "module/module.hpp"
#include "tables/corner_tables.hpp"

namespace golden {
namespace {

using kingpin::fixed::Fixed;
using F = Fixed;

// One line of the run's output, through the platform's print_line.
struct Line : target_text::Line {
  Line() : target_text::Line(print_line) {}
};

kingpin::CornerGeometry<F> fs_front() { return default_corner::geometry(); }

void math() {
  const int64_t samples[] = {1,         7,         1000,         16777216,
                             123456789, -98765432, 5000000000LL, -7696581394432LL};
  for (int64_t a : samples) {
    for (int64_t b : samples) {
      const F x = F::from_raw(a), y = F::from_raw(b);
      Line() << "math " << a << " " << b << " * " << (x * y) << " / " << (x / y) << " atan2 "
             << kingpin::fixed::atan2_deg(x, y);
    }
    const F x = F::from_raw(a);
    Line() << "sqrt " << a << " " << kingpin::fixed::sqrt(x) << " asin "
           << kingpin::fixed::asin_deg(x / F::from_int(1 << 14));
  }
}

void solver() {
  kingpin::Linkage<F> k = {};
  const kingpin::GeometryCheck<F> check = kingpin::make_linkage(fs_front(), k);
  Line() << "linkage fault " << static_cast<int64_t>(check.fault);
  kingpin::Pose<F> p = kingpin::design_pose(k);
  const kingpin::Target<F> to = {F::from_ratio(75, 2), F::from_ratio(-49, 4)};
  const kingpin::SolveReport<F> r = kingpin::march(k, p, {F(), F()}, to);
  const kingpin::Characteristics<F> c = kingpin::characteristics(k, p, to);
  Line() << "march status " << static_cast<int64_t>(r.status) << " iterations " << r.iterations
         << " ubj " << p.ubj.x << " " << p.ubj.y << " " << p.ubj.z << " tro " << p.tro.x << " "
         << p.tro.y << " " << p.tro.z;
  Line() << "alignment " << c.camber_deg << " " << c.toe_deg << " " << c.caster_deg << " "
         << c.kpi_deg << " " << c.scrub_mm << " " << c.trail_mm << " rc " << c.roll_centre.a
         << " mr " << c.motion_ratio.a << " residual " << c.residual_mm;
}

kingpin::tables::CornerTables g_tables;  // static storage, as on a target

class Bus : public kingpin::module::FrameSink, public kingpin::module::Clock {
 public:
  bool send(const kingpin::can::CanFrame& f) override {
    for (int i = 0; i < 8; ++i) crc_ = static_cast<uint16_t>((crc_ ^ f.data[i]) * 31u + f.id);
    ++frames_;
    return true;
  }
  uint64_t now_us() const override { return now_; }
  uint64_t now_ = 0;
  uint16_t crc_ = 0;
  int64_t frames_ = 0;
};

void tables_and_module() {
  const kingpin::module::ConfigureResult r =
      kingpin::module::configure(fs_front(), default_corner::domain(), g_tables);
  Line() << "configure " << static_cast<int64_t>(r.status) << " id "
         << static_cast<int64_t>(kingpin::module::tables_id(g_tables));
  const int64_t points[][2] = {{0, 0}, {37, -13}, {-59, 19}, {60, 20}, {-75, 3}};
  for (const auto& pt : points) {
    const kingpin::tables::Estimate e = kingpin::tables::estimate(
        g_tables, F::from_raw(pt[0] * 8388608), F::from_raw(pt[1] * 8388608));
    Line l;
    l << "estimate " << pt[0] << " " << pt[1];
    for (const F v : e.value) l << " " << v;
    l << " clamped " << static_cast<int64_t>(e.travel_clamped)
      << static_cast<int64_t>(e.rack_clamped);
  }
  Bus bus;
  kingpin::module::Module m(bus, bus);
  m.set_corner(kingpin::can::Corner::fl, &g_tables);
  m.set_corner(kingpin::can::Corner::fr, &g_tables);
  for (int step = 0; step < 200; ++step) {
    bus.now_ = static_cast<uint64_t>(step) * 5000u;
    const uint8_t counter = static_cast<uint8_t>(step & 15);
    if (step % 2 == 0) {
      m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRackPositionId,
                                             (step * 37) % 4000 - 2000, 0, counter));
      m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRideHeightId, (step * 53) % 9000 - 4500,
                                             0, counter));
    }
    if (step < 100)
      m.on_frame(kingpin::can::encode_sensor(kingpin::can::kRideHeightId + 1, step * 40 - 2000, 0,
                                             counter));
    m.tick();
  }
  const kingpin::module::Counters& c = m.counters();
  Line() << "module frames " << bus.frames_ << " crc " << static_cast<int64_t>(bus.crc_) << " rx "
         << c.rx << " used " << c.used << " rejected " << c.rejected() << " lost " << c.lost
         << " timeouts " << c.timeouts;
}

}  // namespace

int run() {
  math();
  solver();
  tables_and_module();
  Line() << "end";
  return 0;
}

}  // namespace golden
