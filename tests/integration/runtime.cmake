add_executable(runtime_over_fastdds_test runtime_over_fastdds_test.cc)
target_include_directories(runtime_over_fastdds_test PRIVATE . ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(runtime_over_fastdds_test PRIVATE activedoor_runtime_fastdds GTest::gtest_main)
target_compile_definitions(runtime_over_fastdds_test PRIVATE
  ACTIVEDOOR_CLI="$<TARGET_FILE:activedoor>" ACTIVEDOOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(runtime_over_fastdds_test activedoor)
activedoor_warnings(runtime_over_fastdds_test)
gtest_discover_tests(runtime_over_fastdds_test PROPERTIES LABELS integration)

# SIGKILL and restart of the control ECU as a separate process beside the world and hal process.
add_test(NAME control_ecu_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/control_ecu_restart.sh $<TARGET_FILE:activedoor>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/control-ecu-restart 86)
# Real time: alone, so that the suite's other tests do not take the CPU its deadlines need.
set_tests_properties(control_ecu_restart PROPERTIES LABELS integration TIMEOUT 900 RUN_SERIAL TRUE)
