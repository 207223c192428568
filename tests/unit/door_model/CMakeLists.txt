# The nominal door model shared by estimator and controllers.
add_executable(door_model_unit_tests swing_door_model_test.cc)
target_link_libraries(door_model_unit_tests PRIVATE activedoor_door_model activedoor_sim_models
                      GTest::gtest_main)
activedoor_warnings(door_model_unit_tests)
gtest_discover_tests(door_model_unit_tests PROPERTIES LABELS unit)
