# Collision library: door hull and body boxes against the obstacle set on FCL 0.7 (distances,
# penetration, danger levels, phi_obs, clamping) and the merge of obstacle sets by source.
# No middleware.
add_library(activedoor_collision STATIC
  src/collision_scene.cc
  src/danger_levels.cc
  src/door_hull.cc
  src/obstacle_sources.cc
  src/swing_door_collision.cc
)
target_include_directories(activedoor_collision PUBLIC include)
target_link_libraries(activedoor_collision PUBLIC Eigen3::Eigen activedoor_config
                      PRIVATE fcl activedoor_sim_models)
activedoor_warnings(activedoor_collision)

# perception.collision: binds the library to obstacle_set / door_estimate -> collision_state,
# clamping_warning. The default geometry file is the source tree's (a deployment sets its own).
add_library(activedoor_collision_component STATIC
  src/collision_component.cc
  src/register.cc
)
target_include_directories(activedoor_collision_component PUBLIC include)
target_link_libraries(activedoor_collision_component PUBLIC activedoor_collision
                      activedoor_runtime)
target_compile_definitions(activedoor_collision_component PUBLIC
  ACTIVEDOOR_DEFAULT_DOOR_GEOMETRY="${PROJECT_SOURCE_DIR}/sim/params/door_geometry_bmw6.yaml")
activedoor_warnings(activedoor_collision_component)
