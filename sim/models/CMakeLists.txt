# Plant models: detailed 1-DOF swing door with spindle actuator or semi-active damper,
# two-link and pivotable sliding doors, door geometry, parameter files.
add_library(activedoor_sim_models STATIC
  src/air_ventilation.cc
  src/door_detent.cc
  src/door_geometry.cc
  src/door_gravity.cc
  src/lookup_table_1d.cc
  src/lookup_table_2d.cc
  src/param_reader.cc
  src/pivotable_sliding_door.cc
  src/rubber_packing.cc
  src/semi_active_damper.cc
  src/spindle_actuator.cc
  src/spindle_drive.cc
  src/spindle_kinematics.cc
  src/spindle_params.cc
  src/swing_door_model.cc
  src/swing_door_params.cc
  src/swing_door_plant.cc
  src/two_dof_door_plant.cc
  src/two_dof_params.cc
  src/two_link_door.cc
)
target_include_directories(activedoor_sim_models PUBLIC include ${ACTIVEDOOR_SIM_RESULT_INCLUDE})
target_link_libraries(activedoor_sim_models PUBLIC Eigen3::Eigen activedoor_config)
target_compile_features(activedoor_sim_models PUBLIC cxx_std_20)
activedoor_warnings(activedoor_sim_models)
