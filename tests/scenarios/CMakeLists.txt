# Lock-step scenario tests of the 1-DOF door stack: every *.yaml here and every swing-door
# scene of sim/scenarios runs through the whole
# stack (world, hal on an in-process CAN bus, estimator, state machine, controllers) and each
# of its expectations must hold. Run folders land in the build tree (scenario-runs/).
add_executable(scenario_tests scenario_test.cc)
target_link_libraries(scenario_tests PRIVATE activedoor_sim_run activedoor_all_components yaml-cpp
                      GTest::gtest_main)
target_compile_definitions(scenario_tests PRIVATE
  ACTIVEDOOR_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ACTIVEDOOR_SHIPPED_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios"
  ACTIVEDOOR_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params"
  ACTIVEDOOR_SCENARIO_RUNS="${CMAKE_CURRENT_BINARY_DIR}/scenario-runs")
activedoor_warnings(scenario_tests)
gtest_discover_tests(scenario_tests PROPERTIES LABELS scenario TIMEOUT 300)

# A subset with --hil (label hil, run by tools/run-tests inside tools/vcan-sandbox): the door's
# two ECUs (deployment/door_hal_ecu.yaml, door_control_ecu.yaml) as processes of their own over
# Fast DDS, the simulated door ECUs on vcan0, all on the world's simulated clock, so a busy host
# changes how long a run takes, not its result. hil_scenario.sh also runs the scenario in
# lock-step and checks both agree; the first one runs twice and must repeat byte for byte.
set(hil_domain 70)
set(hil_repeat --repeat)
foreach(scenario auto_open_pillar touch_during_auto_open hand_swing_to_pillar notch_roll_5deg
                 locking_support clamping_stop_and_reverse sensor_silent sensor_bad_crc)
  add_test(NAME scenario_hil.${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_scenario.sh $<TARGET_FILE:activedoor>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/scenario-runs/hil-${scenario} ${hil_domain}
                   ${hil_repeat})
  set_tests_properties(scenario_hil.${scenario} PROPERTIES LABELS hil TIMEOUT 600)
  math(EXPR hil_domain "${hil_domain} + 1")
  set(hil_repeat once)
endforeach()

# The same on a host without vcan (label scenario, in the default preset): the world and the hal
# in one process on the in-process CAN bus (deployment/live_door_world.yaml), the control stack
# as a second process, over Fast DDS on the world's simulated clock.
set(multiprocess_domain 90)
set(multiprocess_repeat --repeat)
foreach(scenario auto_open_pillar hand_swing_to_pillar sensor_bad_crc)
  add_test(NAME scenario_multiprocess.${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_scenario.sh $<TARGET_FILE:activedoor>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/scenario-runs/multiprocess-${scenario}
                   ${multiprocess_domain} ${multiprocess_repeat}
                   --world ${PROJECT_SOURCE_DIR}/deployment/live_door_world.yaml
                   --ecus ${PROJECT_SOURCE_DIR}/deployment/door_control_ecu.yaml)
  set_tests_properties(scenario_multiprocess.${scenario} PROPERTIES LABELS scenario TIMEOUT 600)
  math(EXPR multiprocess_domain "${multiprocess_domain} + 1")
  set(multiprocess_repeat once)
endforeach()
