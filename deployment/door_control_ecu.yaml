# The door's control stack over DDS: estimation, obstacle detection, the collision check, the
# mode of operation and the two control laws. Fed by the hal's sensor_frame and
# ultrasonic_ranges; its actuator_command goes back through the hal's gate.
ecu: door_control_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
  - name: estimator
    type: door.state_estimation
  # The door's collision check on the sensed obstacle_set (the hal's ultrasonic array):
  # collision_state (phi_obs, danger level) and clamping_warning.
  - name: collision
    type: perception.collision
  - name: state_machine
    type: door.state_machine
    parameters:
      # Fully open stays short of the manual door stop (end stop 1.20 rad minus the impedance
      # law's 0.03 rad stop margin), so the notch, not the stop, holds an opened door.
      max_opening: 1.15
  - name: motion_control
    type: door.motion_control
  - name: impedance_control
    type: door.impedance_control
  - name: obstacle_detection
    type: perception.obstacle_detection
