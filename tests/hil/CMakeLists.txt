# Hardware-in-the-loop tests: CAN on vcan interfaces through tools/vcan-sandbox (natively where the
# kernel has vcan, else inside User-Mode Linux).
add_test(NAME vcan_sandbox
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vcan_sandbox_test.sh)
set_tests_properties(vcan_sandbox PROPERTIES LABELS hil TIMEOUT 120)

# The clocks inside the sandbox (tools/uml/clock_shim.c in User-Mode Linux) agree with its kernel's.
add_executable(clock_shim_check clock_shim_check.cc)
add_test(NAME vcan_sandbox_clock
         COMMAND ${PROJECT_SOURCE_DIR}/tools/vcan-sandbox --no-stdin --timeout 60 -- $<TARGET_FILE:clock_shim_check>)
set_tests_properties(vcan_sandbox_clock PROPERTIES LABELS hil TIMEOUT 120)

# `activedoor can` and the hal process against can-utils (candump, cansend) on vcan0.
foreach(mode send crc hal)
  add_test(NAME can_utils_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/can_utils_hil_test.sh $<TARGET_FILE:activedoor> ${mode})
  set_tests_properties(can_utils_${mode} PROPERTIES LABELS hil TIMEOUT 900)
endforeach()

# The real hal process and sim.door_ecus as separate processes on vcan0, over DDS; cansend
# frames that differ only in their CRC byte show the CRC decides (hal_sim_ecus_hil_test.sh).
foreach(mode door crc)
  add_test(NAME hal_sim_ecus_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hal_sim_ecus_hil_test.sh $<TARGET_FILE:activedoor> ${mode})
  # Real time, many process starts and DDS discoveries inside User-Mode Linux: ~2 min on an idle
  # host, several times that on a loaded one. The limit only ends a hang.
  set_tests_properties(hal_sim_ecus_${mode} PROPERTIES LABELS hil TIMEOUT 1200)
endforeach()
