# The scenario runner's pieces: ground-truth clearance, expectation checks, and the world's
# ultrasonic array with the hal in lock-step.
add_executable(sim_runner_unit_tests contact_expectations_test.cc door_clearance_test.cc
               door_contact_world_test.cc
               expectations_test.cc run_trace_test.cc
               ultrasonic_world_test.cc)
target_include_directories(sim_runner_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sim_runner_unit_tests PRIVATE activedoor_sim_runner activedoor_hal
                      activedoor_obstacle_detection_component GTest::gtest_main)
target_compile_definitions(sim_runner_unit_tests PRIVATE
  ACTIVEDOOR_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params"
  ACTIVEDOOR_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/tests/scenarios")
activedoor_warnings(sim_runner_unit_tests)
gtest_discover_tests(sim_runner_unit_tests PROPERTIES LABELS unit)
