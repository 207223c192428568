# End-to-end latency sensor frame on (v)can -> hal -> DDS -> trivial controller -> DDS -> hal ->
# actuator frame on (v)can, three processes (included by tests/bench/CMakeLists.txt). Needs a
# vcan interface, so it runs with the HIL tests inside tools/vcan-sandbox (labels bench, hil).
add_executable(can_loop_latency ${CMAKE_CURRENT_LIST_DIR}/can_loop_latency.cc)
target_compile_definitions(can_loop_latency PRIVATE
  ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
target_link_libraries(can_loop_latency PRIVATE activedoor_bench_latency activedoor_hal
                      activedoor_runtime_fastdds)
activedoor_warnings(can_loop_latency)
add_test(NAME can_loop_latency
         COMMAND can_loop_latency --interface vcan0 --samples 300 --domain 84)
set_tests_properties(can_loop_latency PROPERTIES LABELS "bench;hil" TIMEOUT 300)
