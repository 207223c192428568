# The whole 1-DOF door in one process on a simulated clock, for `activedoor sim <scenario>`:
# the scenario's world (simulated door ECUs, user, buttons, obstacles) on an in-process CAN
# bus with the hal, and the door's control stack (with obstacle detection on the hal's
# ultrasonic ranges) over the lock-step transport. `activedoor sim` sets the world's
# `scenario` and `run_dir` parameters.
ecu: sim_1dof
door: front_left
binding: lockstep
seed: 1
qos_profiles: qos_profiles.yaml
components:
  - name: world
    type: sim.scenario
    parameters:
      can_interface: inproc:door_bus
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: inproc:door_bus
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
