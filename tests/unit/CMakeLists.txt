# Unit tests: algorithms and the runtime in lock-step, no DDS and no CAN.
add_executable(runtime_unit_tests
  component_test.cc
  deployment_test.cc
  lockstep_test.cc
  loop_delivery_test.cc
  qos_test.cc
  shared_clock_test.cc
)
target_include_directories(runtime_unit_tests PRIVATE .)
target_link_libraries(runtime_unit_tests PRIVATE activedoor_runtime activedoor_deployment
                      activedoor_demo GTest::gtest_main)
activedoor_warnings(runtime_unit_tests)
gtest_discover_tests(runtime_unit_tests PROPERTIES LABELS unit)

add_subdirectory(can)
add_subdirectory(sim)
add_subdirectory(devices)
add_subdirectory(gate)
add_subdirectory(hal)
add_subdirectory(sim_ecus)
add_subdirectory(door_model)
add_subdirectory(state_estimation)
add_subdirectory(state_machine)
add_subdirectory(motion_control)
add_subdirectory(impedance_control)
add_subdirectory(obstacle_detection)
add_subdirectory(sim_runner)
add_subdirectory(config)
add_subdirectory(collision)
add_subdirectory(stereo_obstacles)
add_subdirectory(planning)

# Everything the sanitizer preset builds and runs.
add_custom_target(unit_tests DEPENDS runtime_unit_tests sim_unit_tests can_unit_tests can_fuzz_tests
                  can_command_tests
                  can_bus_load devices_unit_tests gate_unit_tests hal_unit_tests sim_ecus_unit_tests
                  door_model_unit_tests state_estimation_unit_tests state_machine_unit_tests
                  motion_control_unit_tests impedance_control_unit_tests
                  obstacle_detection_unit_tests sim_runner_unit_tests
                  config_unit_tests collision_unit_tests stereo_obstacles_unit_tests
                  planning_unit_tests)
