# Collision checks per cycle vs the naive all-pairs loop (thesis 3.3.1's scene); included by
# tests/bench/CMakeLists.txt. Prints figures, asserts nothing. FCL directly for the baseline loop.
add_executable(collision_bench ${CMAKE_CURRENT_LIST_DIR}/collision_bench.cc)
get_filename_component(collision_bench_params ${CMAKE_CURRENT_LIST_DIR}/../../sim/params ABSOLUTE)
target_compile_definitions(collision_bench PRIVATE
                           ACTIVEDOOR_SIM_PARAMS_DIR="${collision_bench_params}")
target_link_libraries(collision_bench PRIVATE activedoor_collision activedoor_sim_models fcl
                      Threads::Threads)
activedoor_warnings(collision_bench)
add_test(NAME collision_bench COMMAND collision_bench --poses 10000)
set_tests_properties(collision_bench PROPERTIES LABELS bench TIMEOUT 600)
