# Path planning of the two-link door (thesis Tab. 3.3 / 3.4): each planner alone against the
# Generalized OR portfolio on Scenario 4 and its 400-obstacle variant; included by
# tests/bench/CMakeLists.txt. Prints figures, asserts nothing.
add_executable(planning_bench ${CMAKE_CURRENT_LIST_DIR}/planning_bench.cc)
get_filename_component(planning_bench_scenarios ${CMAKE_CURRENT_LIST_DIR}/../../sim/scenarios
                       ABSOLUTE)
target_compile_definitions(planning_bench PRIVATE
                           ACTIVEDOOR_SCENARIOS_DIR="${planning_bench_scenarios}")
target_link_libraries(planning_bench PRIVATE activedoor_planning_test_scene)
activedoor_warnings(planning_bench)
add_test(NAME planning_bench COMMAND planning_bench --runs 20)
set_tests_properties(planning_bench PROPERTIES LABELS bench TIMEOUT 900)
