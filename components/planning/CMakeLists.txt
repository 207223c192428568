# Planning library: joint-space path planning of the two-DOF doors on OMPL 1.5 with the
# Generalized OR portfolio, FCL validity checking, path simplification and a time-parameterised
# trajectory. No middleware.
add_library(activedoor_planning STATIC
  src/door_links.cc
  src/door_motion_validator.cc
  src/door_validity_checker.cc
  src/joint_trajectory.cc
  src/obstacle_scene.cc
  src/path_planner.cc
  src/planner_portfolio.cc
)
target_include_directories(activedoor_planning PUBLIC include)
# activedoor_collision for its obstacle type (collision/obstacle.h, the obstacle_set's fields).
target_link_libraries(activedoor_planning PUBLIC activedoor_ompl activedoor_sim_models
                      activedoor_collision Eigen3::Eigen Threads::Threads PRIVATE fcl)
activedoor_warnings(activedoor_planning)
