# components/obstacle_detection: the ultrasonic array's geometry and spheres (no middleware), then
# perception.obstacle_detection in lock-step.
add_executable(obstacle_detection_unit_tests
  echo_spheres_test.cc
  obstacle_detection_test.cc
  ultrasonic_array_test.cc
)
target_include_directories(obstacle_detection_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(obstacle_detection_unit_tests PRIVATE activedoor_obstacle_detection_component
                      GTest::gtest_main)
activedoor_warnings(obstacle_detection_unit_tests)
gtest_discover_tests(obstacle_detection_unit_tests PROPERTIES LABELS unit)
