schema: activedoor.scenario/1
name: auto_close_into_lock
description: "Automatic closing from 0.9 rad: the closing approach reaches the lock inside its speed window."
source: "5.2.3.2"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.9, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 21}
commands:
  - {at: 0.3, signal: AC}
expect:
  - {kind: mode_sequence, modes: [AUTO_CLOSE, READY]}
  - {kind: latched, value: true, by: 4.5}
  - {kind: latch_speed, min: 0.1, max: 0.6}
