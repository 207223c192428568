# deployment/door_control_ecu.yaml for the UML rig (see door_hal_ecu.yaml here): the estimate
# may pause for 10 periods before it counts as lost.
ecu: door_control_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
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
