# A simulated rectified stereo camera: ray casting of the scene's analytic primitives into a
# grey image pair with exact ground-truth depth and disparity (issue 14). Plain C++ on
# simulated time; the calibration type comes from the stereo obstacle detection library.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(activedoor_sim_camera STATIC
  src/render_scene.cc
  src/stereo_renderer.cc
  src/surface_texture.cc
)
target_include_directories(activedoor_sim_camera PUBLIC include)
target_link_libraries(activedoor_sim_camera PUBLIC activedoor_sim_models activedoor_sim_scenarios
                      activedoor_stereo_obstacles opencv_core PRIVATE opencv_imgproc)
activedoor_warnings(activedoor_sim_camera)
