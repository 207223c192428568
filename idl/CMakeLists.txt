# The interfaces of the product. Each .idl is one interface group; the build generates the
# Fast DDS C++ types, the Cyclone DDS C types and the introspection around them
# (see cmake/ActiveDoorIdl.cmake for the targets and include paths).
#
# Listed explicitly (dependencies first, then in the order of the control cycle), so adding a
# file is a visible change; the order is also the order of runtime::AllTopicTypes().
activedoor_idl_libraries(activedoor_msgs
  IDL_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
  FILES
    common.idl
    sensor_frame.idl
    ultrasonic_ranges.idl
    door_estimate.idl
    door_mode.idl
    user_command.idl
    actuator.idl
    obstacle_set.idl
    collision_state.idl
    clamping_warning.idl
    path.idl
    plan.idl
    health.idl
    sim_clock.idl
)
