schema: activedoor.scenario/1
name: profile_light_swing
description: "The flung door of hand_swing_to_pillar with the light user profile of Tab. 5.5 selected at run time: a moderate push (60 N to 0.35 rad), a lighter door, still stopped before phi_obs."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
profile: light
simulation: {duration: 4.0, step: 0.001, seed: 14}
obstacles:
  # 0.9 m from the hinge, first contact near 1.1 rad: with the hal's 50 N m the door stops from
  # 2 rad/s in about 0.6 rad, so the post stands that far beyond where the hand lets go.
  - {name: post, type: cylinder, center: [0.99, -1.71, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 60, release_angle: 0.35}
expect:
  - {kind: within_phi_obs}
  - {kind: no_collision}
