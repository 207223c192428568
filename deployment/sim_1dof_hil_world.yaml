# The world of `activedoor sim --hil`: the simulated door ECUs on vcan0 with the scenario's
# user, buttons and obstacles, publishing over DDS. The door's own ECUs run as separate
# processes (door_hal_ecu.yaml, door_control_ecu.yaml).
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
