# The nominal 1-DOF door model shared by the estimator and the control laws (no middleware).
add_library(activedoor_door_model STATIC src/swing_door_model.cc)
target_include_directories(activedoor_door_model PUBLIC include)
target_link_libraries(activedoor_door_model PUBLIC Eigen3::Eigen)
activedoor_warnings(activedoor_door_model)
