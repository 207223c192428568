# The scenario runner's pieces: ground-truth clearance, expectation checks.
add_executable(sim_runner_unit_tests door_clearance_test.cc expectations_test.cc)
target_link_libraries(sim_runner_unit_tests PRIVATE activedoor_sim_runner GTest::gtest_main)
target_compile_definitions(sim_runner_unit_tests PRIVATE
  ACTIVEDOOR_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(sim_runner_unit_tests)
gtest_discover_tests(sim_runner_unit_tests PROPERTIES LABELS unit)
