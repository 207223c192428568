# impedance_control: the control law of manual operation (thesis 5.2.4-5.2.5): model
# feed-forward, virtual door impedance, the four schemes, user profiles, inverse actuator model.
add_library(activedoor_impedance_control STATIC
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
