# Unit tests of the collision library: hand-computed distances, phi_obs against analytic
# pillar and wall cases, danger-level boundaries, clamping, the merge of obstacle sources; the
# perception.collision component in lock-step; the pruned queries against naive loops.
add_executable(collision_unit_tests
  collision_scene_test.cc
  collision_component_test.cc
  danger_levels_test.cc
  obstacle_sources_test.cc
  pruning_equivalence_test.cc
  swing_door_collision_test.cc
)
# FCL directly for the independent naive loop of pruning_equivalence_test.
target_link_libraries(collision_unit_tests PRIVATE activedoor_collision_component fcl
                      GTest::gtest_main)
target_include_directories(collision_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(collision_unit_tests PRIVATE
  ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(collision_unit_tests)
gtest_discover_tests(collision_unit_tests PROPERTIES LABELS unit)
