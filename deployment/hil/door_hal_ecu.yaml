# deployment/door_hal_ecu.yaml for the vcan sandbox's User-Mode Linux: one slow CPU (every
# system call traps into the UML kernel; a CAN -> DDS -> CAN round trip takes ~20 ms there),
# where the 1 kHz door cannot keep its deadlines. The door runs at 100 Hz and every freshness
# limit is scaled to it: a stale sensor frame is 3 periods, a stale command 5. Paired with
# door_control_ecu.yaml and sim_world.yaml here.
ecu: door_hal_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
      control_period: 10000
      sensor_timeout: 15
      command_timeout: 50
      slow_frame_timeout_cycles: 25
