# Unit tests of impedance_control: the algorithm pieces against their equations, the law in a
# closed loop with the simulator's detailed swing door plant, the door.impedance_control
# component in lock-step, and the component behind the hal, the simulated ECUs and the EKF.
add_executable(impedance_control_unit_tests
  behind_the_hal_test.cc
  collision_rendering_test.cc
  closed_loop_collision_test.cc
  closed_loop_test.cc
  impedance_control_component_test.cc
  impedance_terms_test.cc
  inverse_actuator_model_test.cc
  overpowered_stop_test.cc
)
target_include_directories(impedance_control_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(impedance_control_unit_tests PRIVATE
  activedoor_impedance_control_component
  activedoor_state_estimation_component  # behind_the_hal_test: the real data path
  activedoor_sim_ecus
  activedoor_hal
  activedoor_sim_models
  activedoor_sim_user
  GTest::gtest_main
)
target_compile_definitions(impedance_control_unit_tests PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(impedance_control_unit_tests)
gtest_discover_tests(impedance_control_unit_tests PROPERTIES LABELS unit)
