# obstacle_detection: the obstacles around the door from its sensors. So far the ultrasonic
# array: where its echoes lie (mounts, hinge, cone) and the spheres of one measurement. The
# stereo camera's detection will join it here.
add_library(activedoor_obstacle_detection STATIC
  src/echo_spheres.cc
  src/ultrasonic_array.cc
)
target_include_directories(activedoor_obstacle_detection PUBLIC include
  ${PROJECT_SOURCE_DIR}/components/runtime/include)
target_compile_features(activedoor_obstacle_detection PUBLIC cxx_std_20)
activedoor_warnings(activedoor_obstacle_detection)

# perception.obstacle_detection: binds the library to ultrasonic_ranges, sensor_frame and
# obstacle_set.
add_library(activedoor_obstacle_detection_component STATIC
  src/obstacle_detection.cc
  src/register.cc
)
target_include_directories(activedoor_obstacle_detection_component PUBLIC include)
target_link_libraries(activedoor_obstacle_detection_component PUBLIC activedoor_obstacle_detection
                      activedoor_runtime)
activedoor_warnings(activedoor_obstacle_detection_component)
