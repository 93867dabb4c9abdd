# kingpin bridge on a real vcan (tests/vcan/run_in_vcan.sh: this machine's
# own vcan when `modprobe vcan` works, else a User-Mode Linux guest). Each
# script is one guest boot; `ctest -L vcan` runs them, `-LE vcan` skips them.
# They run in parallel with each other and with the other tests (ctest -j):
# each has a bus of its own (a guest's vcan0, or an interface named after
# its process) and judges what the bridge promises, not how fast this
# machine is, so a busy machine must not fail them; the timeout only ends a
# guest that hangs (run_in_vcan.sh's own is as long).
set(KINGPIN_VCAN_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_in_vcan.sh)
foreach(script bridge_values bridge_faults bridge_load bridge_damper)
  add_test(NAME vcan.${script}
    COMMAND bash ${KINGPIN_VCAN_RUN} bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh
            $<TARGET_FILE:kingpin> ${PROJECT_SOURCE_DIR})
  set_tests_properties(vcan.${script} PROPERTIES
    FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed"
    LABELS vcan
    TIMEOUT 1800)
endforeach()
