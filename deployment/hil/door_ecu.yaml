# deployment/door_ecu.yaml for the vcan sandbox's User-Mode Linux: one slow CPU (every system
# call traps into the UML kernel; a CAN -> DDS -> CAN round trip takes ~20 ms there), where the
# 1 kHz door cannot keep its deadlines. The door runs at 100 Hz and every freshness limit is
# scaled to it: a stale sensor frame is 3 periods, a stale command 5, an estimate gap 10.
# Paired with sim_world.yaml here (`activedoor sim --hil --ecus ... --world ...`).
ecu: door_ecu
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
      sensor_timeout: 30
      command_timeout: 50
      slow_frame_timeout_cycles: 25
  - name: estimator
    type: door.state_estimation
    parameters:
      max_gap: 0.1
      potentiometer_timeout: 0.1
      actuator_status_timeout: 0.1
  - name: state_machine
    type: door.state_machine
    parameters:
      max_opening: 1.15
      estimate_timeout: 0.1
  - name: motion_control
    type: door.motion_control
  - name: impedance_control
    type: door.impedance_control
    parameters:
      max_gap: 0.1
      force_sensor_timeout: 0.05
