schema: activedoor.scenario/1
name: startup_hold_roll_10deg
description: "The stack starts on a car rolled by 10 deg with the door open at rest, and nobody touches it: the door stays where it is from the first cycle."
source: "5.2.2.1, 5.2.3.3, 5.2.4.2 Eq. (5.13), 5.2.4.3 Eq. (5.18)"
# Gravity pulls this door open with 21.8 N m at 0.5 rad; the inclination sensor's first reading
# reaches the estimator only ~0.3 s after start (10 Hz frame, released by the hal's E2E check
# from the fourth frame on), while the state machine hands the door to impedance control after
# its 0.1 s reset. A gravity feed-forward for a level car in between lets the door fall open.
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.5, latched: false}
vehicle: {roll_deg: 10}
simulation: {duration: 2.0, step: 0.001, seed: 21}
expect:
  # With gravity compensated, what acts on the standing door is what the laws leave alone: the
  # detent, 7.6 N m towards its rest at 0.35 rad (mean of its two tables at 0.5 rad), and the
  # start-up gravity's error, at most the accelerometer offset (0.05 m/s^2 -> 0.84 N m). The
  # door notch (1500 N m/rad) takes 8.4 N m with 5.6 mrad; before it engages (0.15 s at rest,
  # i.e. below 0.02 rad/s) the door may creep 0.15 s * 0.02 rad/s = 3 mrad. 8.6 mrad: 0.5 deg.
  - {kind: angle_drift, by: 0.0, value: 0.0087}
  # Never faster than the 0.02 rad/s below which the stack itself counts a door at rest.
  - {kind: max_speed, value: 0.02}
