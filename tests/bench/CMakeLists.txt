# Benchmarks: they print figures (median, p99, max, ratios) and assert nothing. Label `bench`,
# excluded from the default test preset; run them with `ctest --preset default -L bench -V`.
include(raw.cmake)
include(can.cmake)
include(plant.cmake)
include(collision.cmake)
include(collision_loop.cmake)
include(stereo.cmake)

add_executable(latency_runtime_vs_raw latency_runtime_vs_raw.cc runtime_latency.cc)
target_link_libraries(latency_runtime_vs_raw PRIVATE activedoor_bench_latency
                      activedoor_runtime_fastdds)
activedoor_warnings(latency_runtime_vs_raw)
add_test(NAME latency_runtime_vs_raw COMMAND latency_runtime_vs_raw --samples 5000 --domain 72)
set_tests_properties(latency_runtime_vs_raw PROPERTIES LABELS bench TIMEOUT 180)

# state_estimation: EKF vs potentiometer difference + Butterworth on one simulated swing.
add_executable(state_estimation_bench state_estimation_bench.cc
               ${PROJECT_SOURCE_DIR}/tests/unit/state_estimation/simulated_swing.cc)
target_include_directories(state_estimation_bench PRIVATE
                           ${PROJECT_SOURCE_DIR}/tests/unit/state_estimation)
target_compile_definitions(state_estimation_bench PRIVATE
                           ACTIVEDOOR_SIM_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
target_link_libraries(state_estimation_bench PRIVATE activedoor_state_estimation
                      activedoor_sim_sensors activedoor_sim_user)
activedoor_warnings(state_estimation_bench)
add_test(NAME state_estimation_bench COMMAND state_estimation_bench)
set_tests_properties(state_estimation_bench PROPERTIES LABELS bench TIMEOUT 120)

# motion_control: planner sample + control law per cycle, and with a replan.
add_executable(motion_control_bench motion_control_bench.cc)
target_link_libraries(motion_control_bench PRIVATE activedoor_motion_control)
activedoor_warnings(motion_control_bench)
add_test(NAME motion_control_bench COMMAND motion_control_bench)
set_tests_properties(motion_control_bench PROPERTIES LABELS bench TIMEOUT 120)

# state_machine: one cycle of the mode logic, the table lookup, and the component's share of a
# lock-step 1 ms tick.
add_executable(state_machine_bench state_machine_bench.cc)
target_include_directories(state_machine_bench PRIVATE
                           ${PROJECT_SOURCE_DIR}/tests/unit/state_machine)
target_link_libraries(state_machine_bench PRIVATE activedoor_state_machine_component)
activedoor_warnings(state_machine_bench)
add_test(NAME state_machine_bench COMMAND state_machine_bench)
set_tests_properties(state_machine_bench PROPERTIES LABELS bench TIMEOUT 120)

# impedance_control: one cycle of the full impedance law, per scheme.
add_executable(impedance_control_bench impedance_control_bench.cc)
target_link_libraries(impedance_control_bench PRIVATE activedoor_impedance_control)
activedoor_warnings(impedance_control_bench)
add_test(NAME impedance_control_bench COMMAND impedance_control_bench)
set_tests_properties(impedance_control_bench PROPERTIES LABELS bench TIMEOUT 120)

# hal: CAN -> hal -> DDS -> controller -> DDS -> hal -> CAN latency on vcan (labels bench, hil).
include(can_loop.cmake)
include(planning.cmake)
