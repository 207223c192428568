# Unit tests of the simulator: plant physics, actuators, sensors, user, scenarios.
add_executable(sim_unit_tests
  door_contact_test.cc
  door_geometry_test.cc
  door_model_test.cc
  lookup_table_test.cc
  param_file_test.cc
  param_reader_test.cc
  scenario_contact_schema_test.cc
  scenario_loader_test.cc
  semi_active_damper_test.cc
  sensors_test.cc
  spindle_actuator_test.cc
  sim_test_support.cc
  swing_door_plant_test.cc
  two_dof_door_test.cc
  user_test.cc
)
target_include_directories(sim_unit_tests PRIVATE .)
# The shipped parameter sets and scenarios, found relative to this file so that the order
# in which the top level adds sim/ and tests/ does not matter.
get_filename_component(sim_dir ${CMAKE_CURRENT_LIST_DIR}/../../../sim ABSOLUTE)
target_compile_definitions(sim_unit_tests PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${sim_dir}/params"
  ACTIVEDOOR_SIM_SCENARIOS_DIR="${sim_dir}/scenarios")
target_link_libraries(sim_unit_tests PRIVATE activedoor_sim_models activedoor_sim_sensors
                      activedoor_sim_user activedoor_sim_scenarios GTest::gtest_main)
activedoor_warnings(sim_unit_tests)
gtest_discover_tests(sim_unit_tests PROPERTIES LABELS unit)
