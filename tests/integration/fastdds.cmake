# The Fast DDS binding and `activedoor topic` (included by tests/integration/CMakeLists.txt).
add_executable(fastdds_transport_test ${CMAKE_CURRENT_LIST_DIR}/fastdds_transport_test.cc)
# The binding's src/ for zombie_segments.h, a plain function tested on a directory of its own.
target_include_directories(fastdds_transport_test PRIVATE ${CMAKE_CURRENT_LIST_DIR}
                           ${PROJECT_SOURCE_DIR}/components/runtime/fastdds/src)
target_link_libraries(fastdds_transport_test PRIVATE
  activedoor_runtime_fastdds activedoor_topic_command activedoor_msgs_testing GTest::gtest)
activedoor_warnings(fastdds_transport_test)
# Domains 61-69; discovery makes each test take up to a few seconds.
gtest_discover_tests(fastdds_transport_test PROPERTIES LABELS integration TIMEOUT 60)

# `activedoor topic`: its rules without DDS, and the subcommands against real participants
# (child processes, partitions, a discovery server). Domains 150-169.
add_executable(topic_rules_test ${CMAKE_CURRENT_LIST_DIR}/topic_rules_test.cc)
target_link_libraries(topic_rules_test PRIVATE
  activedoor_topic_command activedoor_msgs GTest::gtest_main)
activedoor_warnings(topic_rules_test)
gtest_discover_tests(topic_rules_test PROPERTIES LABELS unit)

add_executable(topic_command_test ${CMAKE_CURRENT_LIST_DIR}/topic_command_test.cc)
target_include_directories(topic_command_test PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(topic_command_test PRIVATE
  activedoor_runtime_fastdds activedoor_topic_command activedoor_msgs activedoor_msgs_fastdds
  fastrtps GTest::gtest)
activedoor_warnings(topic_command_test)
# Discovery settles after one announcement period (3.5 s); pub and info wait for it as well.
gtest_discover_tests(topic_command_test PROPERTIES LABELS integration TIMEOUT 90)
