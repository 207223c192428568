# The door's control stack over DDS: estimation, the mode of operation and the two control
# laws. Fed by the hal's sensor_frame; its actuator_command goes back through the hal's gate.
ecu: door_control_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
  - name: estimator
    type: door.state_estimation
  - name: state_machine
    type: door.state_machine
  - name: motion_control
    type: door.motion_control
