schema: activedoor.scenario/1
name: manual_push_held_off_pillar
description: "A user pushes the door steadily towards a pillar (30 N at the outer handle) and keeps pushing; the haptic collision rendering (damping zone, repulsive spring, stiff wall) holds the door before contact for as long as he pushes, also after the door stop has released. He lets go: nothing moves the door off the pillar."
source: "4.1.5.2, 3.3.3.2"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.3, latched: false}
simulation: {duration: 7.0, step: 0.001, seed: 41}
obstacles:
  # The post of contact_slam_into_near_post: the door panel first touches it at 0.514 rad.
  - {name: post, type: cylinder, center: [1.749, -1.581, -0.35], radius: 0.08, height: 4.0}
user:
  # 33 N m about the hinge, below the drive's 50 N m: the rendering can hold it.
  - {at: 0.2, action: push, force: 30, release_angle: 0.9}
  - {at: 6.0, action: release}
expect:
  - {kind: no_collision}
