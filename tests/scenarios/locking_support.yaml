schema: activedoor.scenario/1
name: locking_support
description: "The user lets the door go a little before the lock; locking support brings it into the lock inside the lock's speed window."
source: "5.2.4.3 Eq. (5.19)"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.25, latched: false}
simulation: {duration: 4.0, step: 0.001, seed: 17}
user:
  - {at: 0.2, action: push, force: -30, release_angle: 0.12}
expect:
  - {kind: latched, value: true, by: 3.5}
  - {kind: latch_speed, min: 0.1, max: 0.6}
