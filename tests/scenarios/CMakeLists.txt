# Lock-step scenario tests of the 1-DOF door stack: every *.yaml here runs through the whole
# stack (world, hal on an in-process CAN bus, estimator, state machine, controllers) and each
# of its expectations must hold. Run folders land in the build tree (scenario-runs/).
add_executable(scenario_tests scenario_test.cc)
target_link_libraries(scenario_tests PRIVATE activedoor_sim_run activedoor_all_components
                      GTest::gtest_main)
target_compile_definitions(scenario_tests PRIVATE
  ACTIVEDOOR_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ACTIVEDOOR_SCENARIO_RUNS="${CMAKE_CURRENT_BINARY_DIR}/scenario-runs")
activedoor_warnings(scenario_tests)
gtest_discover_tests(scenario_tests PROPERTIES LABELS scenario TIMEOUT 300)
