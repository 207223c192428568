# Unit tests of state_estimation: the EKF and the torque observer on recorded swings of the
# simulator's plant and sensors, and door.state_estimation in lock-step, alone and behind
# sim.door_ecus + hal.door_hal on an in-process CAN bus.
add_executable(state_estimation_unit_tests
  door_ekf_test.cc
  external_torque_observer_test.cc
  inclination_filter_test.cc
  startup_inclination_test.cc
  state_estimator_test.cc
  state_estimator_hal_test.cc
  simulated_swing.cc
)
target_include_directories(state_estimation_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(state_estimation_unit_tests PRIVATE activedoor_state_estimation_component
                      activedoor_sim_sensors activedoor_sim_user activedoor_sim_ecus
                      activedoor_hal GTest::gtest_main)
target_compile_definitions(state_estimation_unit_tests PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(state_estimation_unit_tests)
gtest_discover_tests(state_estimation_unit_tests PROPERTIES LABELS unit)
