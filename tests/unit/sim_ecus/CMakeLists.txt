# The simulated drive ECU and sensor node: the plain simulator, then with hal.door_hal in
# lock-step on an in-process CAN bus.
add_executable(sim_ecus_unit_tests
  door_ecu_simulator_test.cc
  door_ecus_test.cc
  door_lock_model_test.cc
  door_lock_sim_test.cc
  sensor_fault_test.cc
  ultrasonic_test.cc
)
target_include_directories(sim_ecus_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sim_ecus_unit_tests PRIVATE activedoor_sim_ecus activedoor_hal
                      activedoor_obstacle_detection_component GTest::gtest_main)
target_compile_definitions(sim_ecus_unit_tests PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc"
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(sim_ecus_unit_tests)
gtest_discover_tests(sim_ecus_unit_tests PROPERTIES LABELS unit)
