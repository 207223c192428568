# The hal component in lock-step with a fake drive/sensor ECU on an in-process CAN bus.
add_executable(hal_unit_tests button_events_test.cc device_channel_test.cc door_hal_test.cc latency_histogram_test.cc
               reject_log_test.cc)
target_include_directories(hal_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hal_unit_tests PRIVATE activedoor_hal activedoor_state_machine_component
                                             GTest::gtest_main)
target_compile_definitions(hal_unit_tests PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
activedoor_warnings(hal_unit_tests)
gtest_discover_tests(hal_unit_tests PROPERTIES LABELS unit)
