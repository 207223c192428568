# activedoor_hal: the hal component "hal.door_hal" (CAN devices <-> topics, last safety gate)
# and the registry of in-process buses that lock-step runs hand to it by name.
add_library(activedoor_hal STATIC
  src/bus_supervisor.cc
  src/button_events.cc
  src/can_bus_parameters.cc
  src/device_channel.cc
  src/device_parameters.cc
  src/device_topics.cc
  src/door_hal.cc
  src/drive_channel.cc
  src/gate_parameters.cc
  src/latency_histogram.cc
  src/reject_log.cc
  src/in_process_buses.cc
  src/register.cc
)
target_include_directories(activedoor_hal PUBLIC include)
target_link_libraries(activedoor_hal PUBLIC activedoor_runtime activedoor_devices activedoor_gate
                      activedoor_can)
target_compile_definitions(activedoor_hal PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
activedoor_warnings(activedoor_hal)
