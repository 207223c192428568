schema: activedoor.scenario/1
name: manual_flung_into_end_stop
description: "A user flings the door open and pushes on (90 N until 0.65 rad): the drive's 50 N m cannot hold his 99 N m and the door reaches the end stop. The rebound is braked: no spring energy goes back towards closed, the door rests near the stop."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 33}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.65}
expect:
  - {kind: reaches_speed, value: 2.0}
  - {kind: latched, value: false, by: 0.0}
  # The passive end stop hands back at most the impact speed (~1.25 rad/s at 1.2 rad here);
  # the drive brakes at >= (50 + 4 - 8) / 14.38 = 3.2 rad/s^2 (limit + hinge friction - the
  # detent's push when closing near 1.2 rad) after the gate's 50 ms torque swing:
  # 1.25^2 / 6.4 + 0.05 * 1.25 = 0.31 rad, so it rests at >= 1.2 - 0.31 = 0.89 rad.
  - {kind: final_angle, min: 0.89, max: 1.25}
