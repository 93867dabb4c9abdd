#include "app/cmd_tables.hpp"
#include "app/cli_ranges.hpp"

#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/host_tables.hpp"
#include "calibration/rom_header.hpp"
#include "calibration/table_accuracy.hpp"
#include "common/budget_error.hpp"
#include "common/fixed_convert.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "model/geometry_file.hpp"
#include "module/configure.hpp"
#include "vehicle/car_select.hpp"

namespace kingpin::host {
namespace {

struct TablesOptions {
  std::string geometry;
  std::string car;
  std::vector<std::string> corner;  // with --car: front|rear [left|right]
  std::string emit_cpp;
  std::string name;
  int samples = 8;
};

// --corner's words: "front right" as one argument (quoted, as the help
// writes it) or two, "fr"; fl when not given.
std::vector<std::string> wheel_words(const std::vector<std::string>& arguments) {
  if (arguments.empty()) return {"fl"};
  try {
    parse_corner(arguments);
  } catch (const InputError& e) {
    throw InputError(std::string("--corner: ") + e.what());
  }
  return arguments;
}

void print_worst(const char* name, const char* unit, double error, double travel, double rack,
                 double budget) {
  std::printf("  %-7s %.2e %-3s at travel %8.3f mm, rack %7.3f mm  (%3.0f%% of %g %s)\n", name,
              error, unit, travel, rack, 100.0 * error / budget, budget, unit);
}

// Every check that needs no file.
void check(const TablesOptions& o) {
  if (o.emit_cpp == "-")
    throw InputError(
        "--emit-cpp -: standard output carries the tables' report; give the header a file");
  if (o.samples < 1 || o.samples > 64)
    throw InputError("--samples: must be between 1 and 64, got " + std::to_string(o.samples));
  if (o.car.empty() == o.geometry.empty())
    throw InputError(o.car.empty()
                         ? "expected a corner geometry file, or --car CAR.toml"
                         : "--car " + o.car + " and " + o.geometry + ": give one or the other");
  if (o.car.empty() && !o.corner.empty()) throw InputError("--corner: goes with --car");
  if (!o.name.empty() && o.emit_cpp.empty()) throw InputError("--name needs --emit-cpp");
  if (!o.name.empty() && !rom_identifier_problem(o.name).empty())
    throw InputError("--name '" + o.name + "': not a usable C++ identifier: it " +
                     rom_identifier_problem(o.name));
  if (!o.car.empty()) (void)wheel_words(o.corner);
}

void run(const TablesOptions& o) {
  check(o);
  std::optional<OutputFile> header;
  if (!o.emit_cpp.empty())
    header.emplace(o.emit_cpp, "--emit-cpp", std::vector<std::string>{o.geometry, o.car});
  LoadedCorner file;
  std::string source = o.geometry;
  std::string arguments = o.geometry;
  std::string default_name;
  if (o.car.empty()) {
    file = load_geometry(o.geometry);
    default_name = rom_identifier_from(o.geometry);
  } else {
    const CarWheel wheel = load_car_wheel(o.car, wheel_words(o.corner));
    file = {wheel.model().design, wheel.model().source};
    source = wheel.source();
    arguments = "--car " + o.car + " --corner " + corner_prefix(wheel.id);
    // The car's name alone would be the same for every wheel: the four
    // headers of one car could not be in one program.
    default_name = rom_identifier_from(o.car, corner_prefix(wheel.id));
  }
  const Linkage<double> exact = build_linkage(file);
  const CornerTablesReport r = configure_corner_tables(file.design, exact, file.source, o.samples);
  const tables::CornerTables& t = *r.tables;
  const tables::Domain& d = t.domain;
  const uint16_t id = module::tables_id(t);

  std::printf("%s: %s corner\n", source.c_str(),
              d.steered ? "steered (travel x rack)" : "unsteered (travel only)");
  std::printf("grid: %d x %d nodes, %d x %d cells over the domain\n", tables::kTravelNodes,
              d.steered ? tables::kRackNodes : 1, tables::kTravelIntervals,
              d.steered ? tables::kRackIntervals : 0);
  std::printf("  travel %.3f .. %.3f mm, step %.4f mm\n", to_double(d.travel_min),
              to_double(d.travel_max), to_double(t.travel_step));
  if (d.steered)
    std::printf("  rack   %.3f .. %.3f mm, step %.4f mm\n", to_double(d.rack_min),
                to_double(d.rack_max), to_double(t.rack_step));
  std::printf("storage: %zu bytes (%d quantities x %d x %d int32 Q15.16); limit 16384\n",
              sizeof t.coefficients, tables::kQuantities, tables::kRackCoefficients,
              tables::kTravelCoefficients);
  std::printf(
      "interpolation: bicubic spline clamped to the exact edge slopes; outside the "
      "domain: clamped and flagged\n");
  std::printf("geometry id: 0x%04X\n", id);
  if (d.input == tables::TravelInput::damper)
    std::printf(
        "travel sensor: damper, %.3f .. %.3f mm of length change over the whole domain "
        "(%zu bytes more); beyond, clamped and flagged\n",
        to_double(t.damper.length_min), to_double(t.damper.length_max),
        sizeof t.damper.coefficients);
  const tables::Accuracy& a = r.configured.build.accuracy;
  std::printf(
      "worst error, the core's check against its exact solver (%d points: cell centres "
      "and outer edge mid-points):\n",
      a.points);
  for (int q = 0; q < tables::kQuantities; ++q)
    print_worst(kTableQuantityNames[q], kTableQuantityUnits[q], to_double(a.error[q]),
                to_double(a.travel[q]), to_double(a.rack[q]),
                to_double(tables::budget_of(tables::quantity_at(q))));
  if (d.input == tables::TravelInput::damper)
    std::printf(
        "  and from the damper's exact length at %d of them: wheel travel off by at most "
        "%.2e mm\n",
        a.damper_points, to_double(a.damper_travel_error));
  std::printf(
      "worst error against the exact double solver (%d samples, %d per interval per axis):\n",
      r.dense.samples, o.samples);
  for (int q = 0; q < tables::kQuantities; ++q) {
    const WorstError& w = r.dense.worst[q];
    print_worst(kTableQuantityNames[q], kTableQuantityUnits[q], w.error, w.travel, w.rack,
                to_double(tables::budget_of(tables::quantity_at(q))));
  }
  if (d.input == tables::TravelInput::damper)
    std::printf(
        "  and from the damper's exact length at %d of them: wheel travel off by at most "
        "%.2e mm\n",
        r.dense.damper_samples, r.dense.damper_travel_error);
  if (!r.within_budget()) {
    // The report first, then the error: a failed flush changes nothing, the
    // error follows either way.
    (void)std::fflush(stdout);
    throw BudgetError(source + ": tables: the real-time tables miss the accuracy budget: " +
                      r.worst_text() + "; narrow [tables] travel or rack");
  }
  std::printf("within budget: angles 0.005 deg, scrub and trail 0.05 mm\n");
  if (header) {
    write_rom_header(header->stream(), o.name.empty() ? default_name : o.name, arguments, source, t,
                     id);
    header->commit();
  }
}

}  // namespace

void add_tables_command(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<TablesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tables",
      "Build a corner's real-time tables with the fixed-point core; report the grid, storage "
      "and worst error against the exact solver; optionally emit them as a C++ header.");
  cmd->add_option("geometry", o->geometry, "corner geometry, TOML; its [tables] set the domain");
  cmd->add_option("--car", o->car, "a vehicle file instead: the tables of one of its wheels");
  cmd->add_option("--corner", o->corner,
                  "with --car: front|rear [left|right] or fl, fr, rl, rr (default fl)")
      ->expected(1, 2);
  cmd->add_option("--emit-cpp", o->emit_cpp,
                  "write the tables as a constexpr C++ header (kingpin::rom::NAME) to FILE")
      ->transform(output_path());
  cmd->add_option(
      "--name", o->name,
      "identifier in the header (default: the file's stem; with --car, the car file's stem and "
      "the wheel, e.g. fs_car_fr)");
  cmd->add_option("--samples", o->samples, "accuracy samples per grid interval per axis (1..64)")
      ->capture_default_str();
  cmd->footer(
      "Exit status: 0 done, 1 output failure, 2 bad geometry or options, 3 a point "
      "of the domain the linkage cannot reach, 4 the tables miss the accuracy budget "
      "(0.005 deg, 0.05 mm): nothing is emitted.");
  cmd->callback([o, mode] {
    if (mode == CommandMode::run)
      run(*o);
    else
      check(*o);
  });
}

}  // namespace kingpin::host
