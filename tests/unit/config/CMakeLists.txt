# The configuration layer (components/runtime/config) and every shipped YAML file of the
# product read by its loader.
add_executable(config_unit_tests document_test.cc node_test.cc shipped_files_test.cc)
target_link_libraries(config_unit_tests PRIVATE activedoor_config activedoor_deployment
                      activedoor_all_components activedoor_sim_scenarios GTest::gtest_main)
target_compile_definitions(config_unit_tests PRIVATE
  ACTIVEDOOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
activedoor_warnings(config_unit_tests)
gtest_discover_tests(config_unit_tests PROPERTIES LABELS unit)
