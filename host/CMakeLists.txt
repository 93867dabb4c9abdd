find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
# GMP (libgmp-dev): exact decoding of DBC signals past 64 bits.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

# Everything but main(), so the tests link the same code the CLI runs.
# One folder per concern; includes name it ("sweep/sweep.hpp"). They point
# one way: app -> {sweep, vehicle, replay, bridge, sensors} -> {model, canlog} -> common.
add_library(kingpin_host STATIC
  calibration/car_option.cpp
  app/cli_ranges.cpp
  app/cmd_bridge.cpp
  app/cmd_corner.cpp
  app/cmd_decode.cpp
  app/cmd_replay.cpp
  app/cmd_sensors.cpp
  app/cmd_sweep.cpp
  app/cmd_tables.cpp
  app/cmd_vehicle.cpp
  app/commands.cpp
  bridge/bridge.cpp
  bridge/latency_histogram.cpp
  canlog/candump_log.cpp
  canlog/dbc_attributes.cpp
  canlog/dbc_file.cpp
  canlog/dbc_finish.cpp
  canlog/dbc_messages.cpp
  canlog/dbc_multiplex.cpp
  canlog/dbc_number.cpp
  canlog/dbc_statements.cpp
  canlog/dbc_tokens.cpp
  canlog/dbc_values.cpp
  canlog/decode_columns.cpp
  canlog/e2e_columns.cpp
  canlog/frame_decoder.cpp
  canlog/log_asc.cpp
  canlog/log_candump.cpp
  canlog/log_candump_output.cpp
  canlog/log_detect.cpp
  canlog/log_text.cpp
  canlog/physical_value.cpp
  canlog/signal_layout.cpp
  common/exact_decimal.cpp
  common/format_fixed.cpp
  common/fixed_convert.cpp
  common/input_file.cpp
  common/output_file.cpp
  common/scratch_dir.cpp
  model/geometry_file.cpp
  model/geometry_writer.cpp
  calibration/host_tables.cpp
  model/corner_record.cpp
  calibration/module_setup.cpp
  calibration/rom_header.cpp
  model/reachable.cpp
  calibration/table_accuracy.cpp
  model/toml_nesting.cpp
  replay/replay.cpp
  replay/replay_plot.cpp
  sensors/damper_lengths.cpp
  sensors/sensor_csv.cpp
  sensors/sensor_profiles.cpp
  sensors/sensor_stream.cpp
  sweep/sweep.cpp
  sweep/sweep_csv.cpp
  sweep/sweep_engines.cpp
  sweep/sweep_plot.cpp
  sweep/sweep_record.cpp
  sweep/sweep_summary.cpp
  vehicle/ackermann.cpp
  vehicle/anti_geometry.cpp
  vehicle/axle_file.cpp
  vehicle/axle_roll_centre.cpp
  vehicle/axle_solve.cpp
  vehicle/car.cpp
  vehicle/car_file.cpp
  vehicle/car_select.cpp
  calibration/car_tables.cpp
  vehicle/ground_frame.cpp
  calibration/module_vehicle.cpp
  vehicle/vehicle_csv.cpp
  vehicle/vehicle_data_file.cpp
  vehicle/vehicle_frame.cpp
  vehicle/vehicle_plot.cpp
  vehicle/vehicle_pose.cpp
  vehicle/vehicle_columns.cpp
  vehicle/vehicle_record.cpp
  vehicle/vehicle_summary.cpp
  vehicle/wheel_on_ground.cpp
  vehicle/vehicle_sweep.cpp
  view/gnuplot_figure.cpp
)
target_include_directories(kingpin_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# `kingpin decode` reads the DBC next to the sources unless given --dbc.
set_source_files_properties(app/cmd_decode.cpp PROPERTIES
  COMPILE_DEFINITIONS KINGPIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kingpin_host
  PUBLIC kingpin_core kingpin_hal tomlplusplus::tomlplusplus CLI11::CLI11 PkgConfig::GMPXX
  PRIVATE kingpin_warnings)

add_executable(kingpin app/main.cpp)
target_compile_definitions(kingpin PRIVATE KINGPIN_VERSION="${PROJECT_VERSION}")
target_link_libraries(kingpin PRIVATE kingpin_host kingpin_warnings)
