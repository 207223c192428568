# Unit tests of motion_control: the planner, the control law, the emergency stop and the
# tracking monitor on their own and against the simulator's detailed door; the component in
# lock-step around the same door.
add_executable(motion_control_unit_tests
  closed_loop_test.cc
  motion_control_component_test.cc
  motion_controller_test.cc
  moving_bound_test.cc
  safety_test.cc
  trajectory_planner_test.cc
)
target_include_directories(motion_control_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(motion_control_unit_tests PRIVATE activedoor_motion_control_component
                      activedoor_sim_models GTest::gtest_main)
target_compile_definitions(motion_control_unit_tests PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(motion_control_unit_tests)
gtest_discover_tests(motion_control_unit_tests PROPERTIES LABELS unit)
