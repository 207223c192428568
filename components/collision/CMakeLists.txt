# Collision library: door hull and body boxes against the obstacle set on FCL 0.7 (distances,
# penetration, danger levels, phi_obs, clamping). No middleware; the component binds it later.
add_library(activedoor_collision STATIC
  src/collision_scene.cc
  src/danger_levels.cc
  src/door_hull.cc
  src/swing_door_collision.cc
)
target_include_directories(activedoor_collision PUBLIC include)
target_link_libraries(activedoor_collision PUBLIC Eigen3::Eigen activedoor_config
                      PRIVATE fcl activedoor_sim_models)
activedoor_warnings(activedoor_collision)
