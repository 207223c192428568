# The configuration layer (components/runtime/config).
add_executable(config_unit_tests document_test.cc node_test.cc)
target_link_libraries(config_unit_tests PRIVATE activedoor_config GTest::gtest_main)
activedoor_warnings(config_unit_tests)
gtest_discover_tests(config_unit_tests PROPERTIES LABELS unit)
