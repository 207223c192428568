# HIL: the simulated door ECUs on vcan0 with the sensor node silent, so the only DoorSensor_Fast
# frames on the bus are those cansend injects (tests/hil/hal_sim_ecus_hil_test.sh crc).
ecu: hil_sim_ecus_silent
door: front_left
binding: fastdds
domain: 83
components:
  - name: door_ecus
    type: sim.door_ecus
    parameters:
      can_interface: vcan0
      sensor_node_fault: silent
