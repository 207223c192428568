schema: activedoor.scenario/1
name: notch_roll_5deg
description: "The door notch holds the door where the user left it, on a car with roll 5 deg, against a light push below its breakaway torque."
source: "5.2.4.3 Eq. (5.18)"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.3, latched: false}
vehicle: {roll_deg: 5}
simulation: {duration: 7.0, step: 0.001, seed: 15}
user:
  - {at: 0.2, action: move_to, target: 0.6}
  # 10 N at the handle for 2 s: 11 N m, more than hinge friction, less than the notch's breakaway
  - {at: 4.0, action: profile, lever: 1.1, keys: [[0, 0], [0.2, 10], [2.2, 10], [2.4, 0]]}
expect:
  - {kind: angle_drift, by: 3.0, value: 0.0087}   # < 0.5 deg
