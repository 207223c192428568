# hal/gate unit tests: the safety gate's rules, the command selector and the command path latch,
# and the ActuatorGate that runs them in order. No bus, no middleware.
add_executable(gate_unit_tests
  actuator_gate_test.cc
  command_path_latch_test.cc
  command_selector_test.cc
  safety_gate_test.cc
)
target_link_libraries(gate_unit_tests PRIVATE activedoor_gate GTest::gtest_main)
activedoor_warnings(gate_unit_tests)
gtest_discover_tests(gate_unit_tests PROPERTIES LABELS unit)
