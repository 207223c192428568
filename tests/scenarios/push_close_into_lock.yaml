schema: activedoor.scenario/1
name: push_close_into_lock
description: "Auto Push Close held until the door is in the lock; releasing the button gives Push Stop."
source: "5.2.3.1, Tab. 5.4"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.9, latched: false}
simulation: {duration: 6.0, step: 0.001, seed: 24}
commands:
  - {at: 0.3, signal: APC, duration: 4.5}
expect:
  - {kind: mode_sequence, modes: [AUTO_PUSH_CLOSE]}
  - {kind: max_speed, value: 0.6}
  - {kind: latched, value: true, by: 5.0}
  - {kind: latch_speed, min: 0.1, max: 0.6}
