# Unit tests of state_machine: the transition table row by row, signal derivation, the mode
# logic's sequences on a simple door, and door.state_machine in lock-step.
add_executable(state_machine_unit_tests
  door_mode_logic_test.cc
  door_state_machine_component_test.cc
  signal_deriver_test.cc
  transition_table_test.cc
)
target_include_directories(state_machine_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(state_machine_unit_tests PRIVATE activedoor_state_machine_component
                      GTest::gtest_main)
activedoor_warnings(state_machine_unit_tests)
gtest_discover_tests(state_machine_unit_tests PROPERTIES LABELS unit)
