cmake_minimum_required(VERSION 3.22)
project(kingpin VERSION 0.1.0 DESCRIPTION "Exact double A-arm kinematics" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Host programs, tests and benchmarks; off for cross builds of the core.
option(KINGPIN_HOST "Build the host CLI, tests and benchmarks" ON)
option(KINGPIN_BENCHMARKS "Build the Google Benchmark targets" ON)
option(KINGPIN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; the fuzz preset)" OFF)

# Warnings are errors in everything we write; third-party headers come in
# through imported targets and so count as system headers.
add_library(kingpin_warnings INTERFACE)
target_compile_options(kingpin_warnings INTERFACE
  -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Wpedantic -Werror)

set(KINGPIN_MPS2 OFF)
if(NOT KINGPIN_HOST AND CMAKE_SYSTEM_PROCESSOR STREQUAL "cortex-m3")
  set(KINGPIN_MPS2 ON)
  # Frame sizes and call graphs beside every object, for the worst-case
  # stack of the frame path (scripts/target-report).
  add_compile_options(-fstack-usage -fcallgraph-info=su)
endif()

include(cmake/rooms.cmake)

add_subdirectory(firmware)
add_subdirectory(hal)

if(KINGPIN_MPS2)
  add_subdirectory(tests/target)  # the mps2-an385 images: firmware, golden run, benchmark
endif()

if(KINGPIN_HOST)
  enable_testing()
  add_subdirectory(host)
  add_subdirectory(tests)
  if(KINGPIN_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()
