schema: activedoor.scenario/1
name: touch_during_auto_open
description: "A touch during the automatic opening stops the door regularly and hands it to the user."
source: "5.2.3.1, Tab. 5.4"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 4.0, step: 0.001, seed: 13}
commands:
  - {at: 0.3, signal: AO}
user:
  - {at: 1.2, action: touch, duration: 2.5}
expect:
  - {kind: mode_sequence, modes: [AUTO_OPEN, REGULAR_STOP, HAND_MODE]}
