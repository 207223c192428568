# The whole door on one ECU: the hal on the door's CAN bus and the control stack in one process
# (topics between them stay in-process). `activedoor sim --hil` runs it against the simulated
# door ECUs on vcan0; door_hal_ecu.yaml + door_control_ecu.yaml split it over two ECUs.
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
  - name: estimator
    type: door.state_estimation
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
