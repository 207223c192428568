# A live door on any host, without vcan: the scenario's world (simulated drive and sensor ECUs,
# user, buttons, obstacles) and the door's hal in one process, sharing the in-process CAN bus
# door_bus, publishing over Fast DDS; the control stack runs as its own process
# (door_control_ecu.yaml). Watch it with `activedoor topic` while it runs:
#   activedoor sim <scenario> --hil --realtime --world deployment/live_door_world.yaml \
#     --ecus deployment/door_control_ecu.yaml
ecu: live_door_world
door: front_left
binding: fastdds
domain: 42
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
