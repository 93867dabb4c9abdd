# libFuzzer targets, built only with -DKINGPIN_FUZZ=ON and clang (the `fuzz`
# preset). fuzz_NAME.cpp defines LLVMFuzzerTestOneInput; its seeds are in
# corpus/NAME/ (an optional NAME.dict beside it). `ctest -L fuzz` runs each
# for KINGPIN_FUZZ_SECONDS: it passes when the run finds no crash, however
# many inputs the machine manages. scripts/fuzz runs them longer and merges
# what they find into corpus/. Counts survived: docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "KINGPIN_FUZZ needs clang's libFuzzer: cmake --preset fuzz")
endif()
set(KINGPIN_FUZZ_SECONDS 6 CACHE STRING "seconds each fuzz target runs under ctest")

add_custom_target(kingpin_fuzzers)

# kingpin_fuzz_target(NAME LIBS...): fuzz_NAME from fuzz_NAME.cpp, linked
# with LIBS, and its ctest fuzz.NAME.
function(kingpin_fuzz_target name)
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ${ARGN} kingpin_warnings)
  target_compile_definitions(${target} PRIVATE KINGPIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(kingpin_fuzzers ${target})
  add_test(NAME fuzz.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_test.sh $<TARGET_FILE:${target}>
            ${KINGPIN_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/found/${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()

kingpin_fuzz_target(geometry kingpin_host)
kingpin_fuzz_target(sensor_csv kingpin_host)
kingpin_fuzz_target(module kingpin_host)
kingpin_fuzz_target(dbc kingpin_host)
kingpin_fuzz_target(candump kingpin_host)
kingpin_fuzz_target(cli kingpin_host)
kingpin_fuzz_target(vehicle kingpin_host)
