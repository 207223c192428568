# The door ECU's hardware layer: the hal on the door's CAN bus, the last safety gate before the
# drive. On a car can_interface is the door bus (can0); `activedoor sim --hil` runs it on vcan0
# against the simulated door ECUs.
ecu: door_hal_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
