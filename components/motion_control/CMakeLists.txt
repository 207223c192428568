# motion_control: trajectory planning, the feedback-linearising PD law, the emergency bang-bang
# stop and the tracking-error monitor of the automatic modes (thesis 5.2.3.2-5.2.3.4).
add_library(activedoor_motion_control STATIC
  src/bound_rate_estimator.cc
  src/emergency_stop.cc
  src/motion_controller.cc
  src/tracking_error_monitor.cc
  src/trajectory.cc
  src/trajectory_planner.cc
)
target_include_directories(activedoor_motion_control PUBLIC include)
target_link_libraries(activedoor_motion_control PUBLIC Eigen3::Eigen activedoor_door_model)
activedoor_warnings(activedoor_motion_control)

# door.motion_control: binds the library to door_estimate, door_mode, collision_state and
# actuator_command.
add_library(activedoor_motion_control_component STATIC
  src/motion_control.cc
  src/register.cc
)
target_include_directories(activedoor_motion_control_component PUBLIC include)
target_link_libraries(activedoor_motion_control_component PUBLIC activedoor_motion_control
                      activedoor_runtime)
activedoor_warnings(activedoor_motion_control_component)
