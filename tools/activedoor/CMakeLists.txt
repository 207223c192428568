add_library(activedoor_deployment STATIC deployment.cc)
target_include_directories(activedoor_deployment PUBLIC .)
target_link_libraries(activedoor_deployment PUBLIC activedoor_runtime PRIVATE activedoor_config)
activedoor_warnings(activedoor_deployment)

include(topic.cmake)

# One scenario run in lock-step (activedoor sim, scenario tests).
add_library(activedoor_sim_run STATIC sim_run.cc sim_hil.cc deployment_buses.cc)
target_include_directories(activedoor_sim_run PUBLIC .)
target_link_libraries(activedoor_sim_run PUBLIC activedoor_deployment activedoor_sim_runner
                      activedoor_hal activedoor_can PRIVATE activedoor_runtime_fastdds)
target_compile_definitions(activedoor_sim_run PUBLIC ACTIVEDOOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
activedoor_warnings(activedoor_sim_run)

# Every component type of the product, for the CLI and the scenario tests.
add_library(activedoor_all_components STATIC all_components.cc)
target_include_directories(activedoor_all_components PUBLIC .)
target_link_libraries(activedoor_all_components PUBLIC activedoor_runtime
  PRIVATE activedoor_demo activedoor_hal activedoor_sim_ecus activedoor_sim_runner
          activedoor_state_estimation_component activedoor_state_machine_component
          activedoor_motion_control_component activedoor_impedance_control_component
          activedoor_collision_component activedoor_obstacle_detection_component)
activedoor_warnings(activedoor_all_components)

# `activedoor can ...` (dump, send, check): a library of its own for its tests.
add_library(activedoor_can_command STATIC can_command.cc)
target_include_directories(activedoor_can_command PUBLIC .)
target_link_libraries(activedoor_can_command PUBLIC activedoor_can)
target_compile_definitions(activedoor_can_command PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
activedoor_warnings(activedoor_can_command)

add_executable(activedoor main.cc launch.cc component_command.cc sim_command.cc)
target_link_libraries(activedoor PRIVATE activedoor_deployment activedoor_runtime_fastdds
                      activedoor_topic_command activedoor_can activedoor_can_command
                      activedoor_sim_run activedoor_all_components)
activedoor_warnings(activedoor)
target_compile_definitions(activedoor PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
