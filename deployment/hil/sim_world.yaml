# The world of `activedoor sim --hil` in the UML rig (see door_hal_ecu.yaml here): the simulated
# door ECUs step and send every 10 ms.
ecu: sim_world
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
  - name: world
    type: sim.scenario
    parameters:
      can_interface: vcan0
      step: 0.01
