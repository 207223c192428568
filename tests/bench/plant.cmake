# Plant step cost and real-time factor of the simulator's door models (issue 4); included by
# tests/bench/CMakeLists.txt. Prints figures, asserts nothing.
add_executable(plant_bench ${CMAKE_CURRENT_LIST_DIR}/plant_bench.cc)
get_filename_component(plant_bench_params ${CMAKE_CURRENT_LIST_DIR}/../../sim/params ABSOLUTE)
target_compile_definitions(plant_bench PRIVATE ACTIVEDOOR_SIM_PARAMS_DIR="${plant_bench_params}")
target_link_libraries(plant_bench PRIVATE activedoor_sim_models activedoor_sim_user
                      activedoor_sim_runner)
activedoor_warnings(plant_bench)
add_test(NAME plant_bench COMMAND plant_bench --steps 200000)
set_tests_properties(plant_bench PROPERTIES LABELS bench TIMEOUT 120)
