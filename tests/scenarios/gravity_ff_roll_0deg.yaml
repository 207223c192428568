schema: activedoor.scenario/1
name: gravity_ff_roll_0deg
description: "A user opens the door by hand on a car with roll 0 deg (compared with the other inclination)."
source: "5.2.4.2 Eq. (5.13)"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.2, latched: false}
vehicle: {roll_deg: 0}
simulation: {duration: 4.0, step: 0.001, seed: 16}
user:
  - {at: 0.2, action: move_to, target: 0.9}
expect:
  - {kind: final_angle, min: 0.8, max: 1.0}
