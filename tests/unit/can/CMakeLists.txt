# hal/can unit tests: no CAN interface needed (the in-process bus stands in for one).
add_executable(can_unit_tests
  bus_off_policy_test.cc
  can_socket_test.cc
  codec_test.cc
  crc8_test.cc
  crc16_test.cc
  dbc_corpus_test.cc
  dbc_parser_test.cc
  dbc_tolerant_test.cc
  door_dbc_test.cc
  e2e_checker_test.cc
  e2e_fault_injection_test.cc
  error_event_test.cc
  frame_test.cc
  frame_timing_test.cc
  generated_codec_test.cc
  in_process_bus_test.cc
)
target_include_directories(can_unit_tests PRIVATE .)
target_compile_definitions(can_unit_tests PRIVATE
  ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc"
  ACTIVEDOOR_CODEGEN_LAYOUTS_DBC="${PROJECT_SOURCE_DIR}/tests/data/codegen_layouts.dbc"
  ACTIVEDOOR_DBC_CORPUS="${PROJECT_SOURCE_DIR}/tests/data/dbc_corpus")
# Codecs generated from a DBC of layouts door.dbc does not use (64-bit, IEEE double, extended
# id, a multiplexor without value table, negative labels), held to the generic codec like the
# door's own (generated_codec_test.cc).
activedoor_dbc_codec(codegen_layouts_codec DBC ${PROJECT_SOURCE_DIR}/tests/data/codegen_layouts.dbc
                     NAME tests/data/codegen_layouts.dbc NAMESPACE activedoor::can::codegen_layouts
                     STEM activedoor/can/codegen_layouts_codec)
target_link_libraries(can_unit_tests PRIVATE activedoor_can activedoor_door_codec_testing
                      codegen_layouts_codec_testing GTest::gtest_main)
activedoor_warnings(can_unit_tests)
gtest_discover_tests(can_unit_tests PROPERTIES LABELS unit)

# SocketCAN against a real interface (vcan0 unless ACTIVEDOOR_CAN_INTERFACE says otherwise):
# run inside the vcan sandbox or on the rig, hence the hil label.
add_executable(can_hil_tests socket_can_hil_test.cc)
target_link_libraries(can_hil_tests PRIVATE activedoor_can GTest::gtest_main)
activedoor_warnings(can_hil_tests)
gtest_discover_tests(can_hil_tests PROPERTIES LABELS hil)

# `activedoor can check` and the dump formatting, without a CAN interface.
add_executable(can_command_tests can_command_test.cc)
target_compile_definitions(can_command_tests PRIVATE
  ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc"
  ACTIVEDOOR_DBC_CORPUS="${PROJECT_SOURCE_DIR}/tests/data/dbc_corpus")
target_link_libraries(can_command_tests PRIVATE activedoor_can_command GTest::gtest_main)
activedoor_warnings(can_command_tests)
gtest_discover_tests(can_command_tests PROPERTIES LABELS unit)
