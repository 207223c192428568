# motion_control: trajectory planning, the feedback-linearising PD law, the emergency bang-bang
# stop and the tracking-error monitor of the automatic modes (thesis 5.2.3.2-5.2.3.4).
add_library(activedoor_motion_control STATIC
  src/emergency_stop.cc
  src/motion_controller.cc
  src/tracking_error_monitor.cc
  src/trajectory.cc
  src/trajectory_planner.cc
)
target_include_directories(activedoor_motion_control PUBLIC include)
target_link_libraries(activedoor_motion_control PUBLIC Eigen3::Eigen activedoor_door_model)
activedoor_warnings(activedoor_motion_control)
