# The world of `activedoor sim --hil` in the UML rig (see door_hal_ecu.yaml here): the simulated
# door ECUs step and send every 10 ms.
ecu: sim_world
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
# The rig's processes stand for separate ECUs, which meet over the network: UDP only.
same_host_transport: udp
components:
  - name: world
    type: sim.scenario
    parameters:
      can_interface: vcan0
      step: 0.01
