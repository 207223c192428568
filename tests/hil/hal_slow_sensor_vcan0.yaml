# HIL: the hal on vcan0 for frames that cansend injects a few per second: a 1 s sensor timeout,
# so a handful of frames with the right CRC and counters 0, 1, 2, ... makes DoorSensor_Fast
# E2E VALID (tests/hil/hal_sim_ecus_hil_test.sh crc).
ecu: hil_hal_slow_sensor
door: front_left
binding: fastdds
domain: 83
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
      sensor_timeout: 1000
      slow_frame_timeout_cycles: 25
