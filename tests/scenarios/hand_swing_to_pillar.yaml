schema: activedoor.scenario/1
name: hand_swing_to_pillar
description: "A user flings the door open at about 2 rad/s towards a post near the end of its swing; the variable door stop brakes it before phi_obs."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
# Ground truth: the array measures a range only, and the hal places each echo on its sensor's
# axis. From the nearly closed door the post (0.9 m from the hinge, off every axis) then looks
# like an obstacle at 0.61 rad instead of 1.07 rad, the door stop brakes the swing early and it
# peaks at 1.83 rad/s, short of the 1.9 rad/s this scene is about.
simulation: {duration: 4.0, step: 0.001, seed: 14, ground_truth_obstacles: true}
obstacles:
  # 0.9 m from the hinge, first contact near 1.1 rad: with the hal's 50 N m the door stops from
  # 2 rad/s in about 0.6 rad, so the post stands that far beyond where the hand lets go.
  - {name: post, type: cylinder, center: [0.99, -1.71, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.45}
expect:
  - {kind: reaches_speed, value: 1.9}
  - {kind: within_phi_obs}
  - {kind: no_collision}
