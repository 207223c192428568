# The world of `activedoor sim --hil` at 200 Hz (see door_ecu_200hz.yaml): the simulated door
# ECUs step and send every 5 ms.
ecu: sim_world
door: front_left
binding: fastdds
domain: 42
qos_profiles: ../qos_profiles.yaml
components:
  - name: world
    type: sim.scenario
    parameters:
      can_interface: vcan0
      step: 0.005
