# activedoor_sim_ecus: simulated drive ECU, sensor node, door lock and remote control of the
# swing door on CAN (DoorEcuSimulator: plant, sensors, command timeout, DoorLockModel with its
# speed window, sensor-node faults, E2E frames) and its component
# "sim.door_ecus", the hal's counterpart in lock-step and on vcan.
add_library(activedoor_sim_ecus STATIC
  src/bus_exchange.cc
  src/door_ecu_simulator.cc
  src/door_ecus.cc
  src/door_lock_model.cc
  src/register.cc
)
target_include_directories(activedoor_sim_ecus PUBLIC include)
target_link_libraries(activedoor_sim_ecus PUBLIC activedoor_runtime activedoor_devices
                      activedoor_can activedoor_hal activedoor_sim_models activedoor_sim_sensors)
target_compile_definitions(activedoor_sim_ecus PRIVATE
  ACTIVEDOOR_DEFAULT_PARAMS_DIR="${PROJECT_SOURCE_DIR}/sim/params")
activedoor_warnings(activedoor_sim_ecus)
