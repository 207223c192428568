schema: activedoor.scenario/1
name: hand_swing_to_pillar
description: "A user flings the door open at about 2 rad/s towards a lamppost; the variable door stop brakes it before phi_obs."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 4.0, step: 0.001, seed: 14}
obstacles:
  - {name: lamppost, type: cylinder, center: [1.55, -1.55, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.3}
expect:
  - {kind: reaches_speed, value: 1.8}
  - {kind: within_phi_obs}
  - {kind: no_collision}
