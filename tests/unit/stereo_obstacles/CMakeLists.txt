# components/stereo_obstacles and sim/camera: calibration, renderer and parameters, then the
# detection's accuracy against the renderer's truth on the App. D.2 scenes (no timing).
add_executable(stereo_obstacles_unit_tests
  stereo_accuracy_test.cc
  stereo_parts_test.cc
  obstacle_set_mapping_test.cc
  stereo_truth.cc
)
target_compile_definitions(stereo_obstacles_unit_tests PRIVATE
                           ACTIVEDOOR_SIM_DIR="${PROJECT_SOURCE_DIR}/sim")
target_link_libraries(stereo_obstacles_unit_tests PRIVATE activedoor_sim_camera
                      activedoor_stereo_obstacles_msg
                      activedoor_sim_scenarios GTest::gtest_main)
activedoor_warnings(stereo_obstacles_unit_tests)
gtest_discover_tests(stereo_obstacles_unit_tests PROPERTIES LABELS unit)
