# deployment/door_ecu.yaml at 200 Hz for real-time rigs that cannot carry 1 kHz: the vcan
# sandbox's User-Mode Linux is one slow CPU (every system call traps into the UML kernel),
# where the 1 kHz door misses its deadlines. Paired with sim_world_200hz.yaml. Timeouts scale
# with the period: a stale sensor frame is 1.5 periods, a stale command 2 periods.
ecu: door_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: ../qos_profiles.yaml
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
      control_period: 5000
      sensor_timeout: 7.5
      command_timeout: 10.0
  - name: estimator
    type: door.state_estimation
  - name: state_machine
    type: door.state_machine
    parameters:
      max_opening: 1.15
  - name: motion_control
    type: door.motion_control
  - name: impedance_control
    type: door.impedance_control
