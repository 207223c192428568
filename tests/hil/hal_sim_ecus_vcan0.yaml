# HIL: the hal on vcan0 against sim.door_ecus in another process. Under User-Mode Linux both
# processes run far below 1 kHz (every syscall is a ptrace round trip), so the 1.5 ms sensor
# timeout of a car would fault all the time: 100 ms here, and 25 cycles (500 ms) for the 20 ms
# lock frames.
ecu: hil_hal
door: front_left
binding: fastdds
domain: 82
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
      sensor_timeout: 100
      slow_frame_timeout_cycles: 25
