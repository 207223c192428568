# Unit tests of the planning library: Scenario 4 solved with a certified clearance, rejected
# queries, trajectory limits, the portfolio's race and adaptation, LazyPRM's roadmap reuse.
add_library(activedoor_planning_test_scene STATIC door_scene.cc)
target_include_directories(activedoor_planning_test_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(activedoor_planning_test_scene PUBLIC activedoor_planning
                      PRIVATE activedoor_sim_scenarios)
target_compile_definitions(activedoor_planning_test_scene PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params"
  ACTIVEDOOR_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")
activedoor_warnings(activedoor_planning_test_scene)

add_executable(planning_unit_tests
  door_links_test.cc
  door_motion_validator_test.cc
  joint_trajectory_test.cc
  path_planner_test.cc
  planner_portfolio_test.cc
)
target_link_libraries(planning_unit_tests PRIVATE activedoor_planning_test_scene
                      GTest::gtest_main)
target_compile_definitions(planning_unit_tests PRIVATE
  ACTIVEDOOR_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")
activedoor_warnings(planning_unit_tests)
gtest_discover_tests(planning_unit_tests PROPERTIES LABELS unit)
