schema: activedoor.scenario/1
name: auto_open_pillar
description: "Automatic opening towards a lamppost: stops at phi_obs short of the goal."
source: "5.2.3.2, App. D.2.1.2"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 12}
obstacles:
  - {name: lamppost, type: cylinder, center: [1.55, -1.55, -0.35], radius: 0.08, height: 4.0}
commands:
  - {at: 0.3, signal: AO}
expect:
  - {kind: opening_limit, value: 0.0087}   # overshoot < 0.5 deg
  - {kind: no_collision}
