schema: activedoor.scenario/1
name: open_from_the_lock
description: "Automatic opening of the latched door: the lock releases first, then the door opens fully."
source: "5.2.3.1, 5.2.3.2"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.0, latched: true}
simulation: {duration: 5.0, step: 0.001, seed: 23}
commands:
  - {at: 0.3, signal: AO}
expect:
  - {kind: latched, value: false, by: 1.0}
  - {kind: opening_limit, value: 0.0087}
