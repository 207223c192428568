# The Fast DDS binding of the runtime's Transport interface.
add_library(activedoor_runtime_fastdds STATIC
  src/endpoint_user_data.cc
  src/fastdds_participant.cc
  src/fastdds_ports.cc
  src/fastdds_qos.cc
  src/zombie_segments.cc
)
target_include_directories(activedoor_runtime_fastdds PUBLIC include PRIVATE src)
target_link_libraries(activedoor_runtime_fastdds
  PUBLIC activedoor_runtime
  PRIVATE fastrtps activedoor_msgs_fastdds)
activedoor_warnings(activedoor_runtime_fastdds)
