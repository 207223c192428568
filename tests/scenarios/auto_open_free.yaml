schema: activedoor.scenario/1
name: auto_open_free
description: "Automatic opening without obstacles: stops at the goal (fully open)."
source: "5.2.3.2"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 11}
commands:
  - {at: 0.3, signal: AO}
expect:
  - {kind: opening_limit, value: 0.0087}   # overshoot < 0.5 deg
  - {kind: mode_sequence, modes: [AUTO_OPEN, READY]}
