schema: activedoor.scenario/1
name: contact_guided_against_post
description: "A user guides the door towards 1.0 rad with a post in the way; the post holds the door, the hand cannot settle at its target and lets go after its time-out."
source: "3.3, 4.2.1.1"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.3, latched: false}
simulation: {duration: 8.0, step: 0.001, seed: 22}
obstacles:
  # The post of contact_slam_into_near_post: first touched at 0.514 rad.
  - {name: post, type: cylinder, center: [1.749, -1.581, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.5, action: move_to, target: 1.0}
expect:
  # The hand's 90 N at 1.1 m press the door onto the post: k delta |slope| = 99 N m gives
  # delta = 0.08 mm (1e6 N/m, 1.28 m), so the door stays at the first touch.
  - {kind: max_angle, value: 0.52}
  # Guided at the hand's 1.5 rad/s reference speed at most, the door reaches the post slower.
  - {kind: max_impact_speed, value: 1.5}
