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

# A subset in real time with --hil (label hil, run by tools/run-tests inside tools/vcan-sandbox):
# the door's two ECUs (hal; control stack) as processes of their own over DDS, the simulated door
# ECUs on vcan, with the UML rig's 100 Hz deployments (deployment/hil/). Not here:
# clamping_stop_and_reverse, whose 50 N limit the door meets at 1 kHz but not at the rig's
# 100 Hz (64 N), and the scenarios compared by the gtest cases above.
set(hil_domain 70)
foreach(scenario auto_open_pillar touch_during_auto_open hand_swing_to_pillar notch_roll_5deg
                 locking_support sensor_silent sensor_bad_crc)
  add_test(NAME scenario_hil.${scenario}
           COMMAND activedoor sim ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.yaml --hil
                   --ecus ${PROJECT_SOURCE_DIR}/deployment/hil/door_hal_ecu.yaml,${PROJECT_SOURCE_DIR}/deployment/hil/door_control_ecu.yaml
                   --world ${PROJECT_SOURCE_DIR}/deployment/hil/sim_world.yaml
                   --domain ${hil_domain} --quiet
                   --out ${CMAKE_CURRENT_BINARY_DIR}/scenario-runs/hil-${scenario})
  set_tests_properties(scenario_hil.${scenario} PROPERTIES LABELS hil TIMEOUT 120)
  math(EXPR hil_domain "${hil_domain} + 1")
endforeach()
