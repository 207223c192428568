# impedance_control: the control law of manual operation (thesis 5.2.4-5.2.5): model
# feed-forward, virtual door impedance, the four schemes, user profiles, inverse actuator model.
add_library(activedoor_impedance_control STATIC
  src/collision_rendering.cc
  src/door_notch.cc
  src/impedance_controller.cc
  src/inverse_actuator_model.cc
  src/locking_support.cc
  src/model_feed_forward.cc
  src/synthetic_damping.cc
  src/user_profile.cc
  src/variable_door_stop.cc
  src/virtual_door_impedance.cc
)
target_include_directories(activedoor_impedance_control PUBLIC include)
target_link_libraries(activedoor_impedance_control PUBLIC Eigen3::Eigen activedoor_door_model)
activedoor_warnings(activedoor_impedance_control)

# door.impedance_control: binds the law to door_estimate / door_mode / user_command /
# collision_state / sensor_frame -> actuator_command.
add_library(activedoor_impedance_control_component STATIC
  src/impedance_control_component.cc
  src/register.cc
)
target_include_directories(activedoor_impedance_control_component PUBLIC include)
target_link_libraries(activedoor_impedance_control_component PUBLIC activedoor_impedance_control
                      activedoor_runtime)
activedoor_warnings(activedoor_impedance_control_component)
