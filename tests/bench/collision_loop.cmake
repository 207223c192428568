# door_estimate -> perception.collision -> collision_state over Fast DDS, two processes, 1 kHz;
# included by tests/bench/CMakeLists.txt. Prints figures, asserts nothing.
add_executable(collision_loop_latency ${CMAKE_CURRENT_LIST_DIR}/collision_loop_latency.cc
               ${CMAKE_CURRENT_LIST_DIR}/runtime_latency.cc)
target_link_libraries(collision_loop_latency PRIVATE activedoor_bench_latency
                      activedoor_collision_component activedoor_runtime_fastdds)
activedoor_warnings(collision_loop_latency)
add_test(NAME collision_loop_latency COMMAND collision_loop_latency --samples 3000 --domain 86)
set_tests_properties(collision_loop_latency PROPERTIES LABELS bench TIMEOUT 180)
