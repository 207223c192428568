# `activedoor topic ...` (included by tools/activedoor/CMakeLists.txt, linked into the CLI).
add_library(activedoor_topic_command STATIC
  ${CMAKE_CURRENT_LIST_DIR}/topic_command.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_discovery.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_discovery_rules.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_echo.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_fields.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_info.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_list.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_pub.cc
  ${CMAKE_CURRENT_LIST_DIR}/topic_subscription.cc
)
target_include_directories(activedoor_topic_command PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(activedoor_topic_command
  PUBLIC activedoor_runtime
  PRIVATE activedoor_runtime_fastdds activedoor_msgs activedoor_msgs_fastdds fastrtps yaml-cpp)
activedoor_warnings(activedoor_topic_command)
