# activedoor_sim_runner: a scenario's world around the control stack (component
# "sim.scenario": simulated door ECUs, user, buttons, ground-truth obstacles, faults), its
# trace, the expectation checks and the run report (summary, CSV, PNG plots).
add_library(activedoor_sim_runner STATIC
  src/door_clearance.cc
  src/expectations.cc
  src/register.cc
  src/run_report.cc
  src/run_trace.cc
  src/scenario_world.cc
)
target_include_directories(activedoor_sim_runner PUBLIC include)
target_link_libraries(activedoor_sim_runner
  PUBLIC activedoor_runtime activedoor_sim_ecus activedoor_sim_scenarios activedoor_sim_user
         activedoor_hal
  PRIVATE activedoor_obstacle_detection opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(activedoor_sim_runner PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(activedoor_sim_runner PRIVATE
  ACTIVEDOOR_DEFAULT_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(activedoor_sim_runner)
