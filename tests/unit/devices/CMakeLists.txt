# hal/devices unit tests: codecs of the door's CAN devices. No bus needed.
add_executable(devices_unit_tests
  door_lock_test.cc
  drive_test.cc
  protected_receiver_test.cc
  sensor_node_test.cc
  ultrasonic_test.cc
)
target_compile_definitions(devices_unit_tests PRIVATE
  ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
target_link_libraries(devices_unit_tests PRIVATE activedoor_devices GTest::gtest_main)
activedoor_warnings(devices_unit_tests)
gtest_discover_tests(devices_unit_tests PROPERTIES LABELS unit)
