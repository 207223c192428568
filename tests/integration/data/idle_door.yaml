schema: activedoor.scenario/1
name: idle_door
description: "A door at rest, unlatched, nothing commanded."
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 300.0, step: 0.001, seed: 1}
expect:
  - {kind: no_collision}
