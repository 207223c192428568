# stereo_obstacles: obstacles around the door from a rectified stereo pair (issue 14):
# calibration, disparity (OpenCV calib3d: StereoSGBM or StereoBM), reprojection to the car
# frame, ground and own-vehicle removal, voxel clustering and primitives sized by the depth
# uncertainty. Plain library, no middleware.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
add_library(activedoor_stereo_obstacles STATIC
  src/point_cloud.cc
  src/stereo_calibration.cc
  src/stereo_obstacle_detector.cc
  src/stereo_params.cc
  src/voxel_clusters.cc
)
target_include_directories(activedoor_stereo_obstacles PUBLIC include
  ${PROJECT_SOURCE_DIR}/components/runtime/include)
target_link_libraries(activedoor_stereo_obstacles PUBLIC Eigen3::Eigen opencv_core opencv_calib3d
                      PRIVATE opencv_imgproc)
target_compile_features(activedoor_stereo_obstacles PUBLIC cxx_std_20)
activedoor_warnings(activedoor_stereo_obstacles)

# The detection's output as the obstacle_set interface, for the component binding.
add_library(activedoor_stereo_obstacles_msg STATIC src/obstacle_set_mapping.cc)
target_link_libraries(activedoor_stereo_obstacles_msg PUBLIC activedoor_stereo_obstacles
                      activedoor_msgs)
activedoor_warnings(activedoor_stereo_obstacles_msg)
