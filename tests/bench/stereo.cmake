# Stereo obstacle detection: image pair -> primitives at VGA, per stage, SGBM against BM, with
# the bad-pixel rate of each configuration on the same images; included by
# tests/bench/CMakeLists.txt. Prints figures, asserts nothing.
add_executable(stereo_bench ${CMAKE_CURRENT_LIST_DIR}/stereo_bench.cc
               ${CMAKE_CURRENT_LIST_DIR}/../unit/stereo_obstacles/stereo_truth.cc)
target_include_directories(stereo_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../unit/stereo_obstacles)
get_filename_component(stereo_bench_sim ${CMAKE_CURRENT_LIST_DIR}/../../sim ABSOLUTE)
target_compile_definitions(stereo_bench PRIVATE ACTIVEDOOR_SIM_DIR="${stereo_bench_sim}")
target_link_libraries(stereo_bench PRIVATE activedoor_sim_camera activedoor_sim_scenarios)
activedoor_warnings(stereo_bench)
add_test(NAME stereo_bench COMMAND stereo_bench --frames 60)
set_tests_properties(stereo_bench PROPERTIES LABELS bench TIMEOUT 900)
