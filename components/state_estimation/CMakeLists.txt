# state_estimation: the door's EKF and external-torque observer (pure library) and the
# door.state_estimation component that binds them to sensor_frame / door_estimate.
add_library(activedoor_state_estimation STATIC
  src/door_ekf.cc
  src/external_torque_observer.cc
  src/inclination_filter.cc
  src/startup_inclination.cc
)
target_include_directories(activedoor_state_estimation PUBLIC include)
target_link_libraries(activedoor_state_estimation PUBLIC Eigen3::Eigen activedoor_door_model)
activedoor_warnings(activedoor_state_estimation)

add_library(activedoor_state_estimation_component STATIC
  src/state_estimator.cc
  src/register.cc
)
target_include_directories(activedoor_state_estimation_component PUBLIC include)
target_link_libraries(activedoor_state_estimation_component PUBLIC activedoor_state_estimation
                      activedoor_runtime)
activedoor_warnings(activedoor_state_estimation_component)
