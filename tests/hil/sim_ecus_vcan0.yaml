# HIL: the simulated door ECUs (drive, sensor node, door lock) on vcan0, a process of their own
# beside the hal (tests/hil/hal_sim_ecus_hil_test.sh door). The door starts in the main latch.
ecu: hil_sim_ecus
door: front_left
binding: fastdds
domain: 82
components:
  - name: door_ecus
    type: sim.door_ecus
    parameters:
      can_interface: vcan0
      initially_latched: true
