schema: activedoor.scenario/1
name: manual_flung_open_free
description: "A user flings the door open with no obstacle (90 N until 0.45 rad, about 2 rad/s) and lets go; the variable door stop takes its energy before the end stop (phi_obs without obstacles = max opening 1.2 rad) and the door rests at the stop."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 4.0, step: 0.001, seed: 32}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.45}
expect:
  - {kind: reaches_speed, value: 1.9}
  # The plant's end stop begins at 1.2 rad: not touched.
  - {kind: max_angle, value: 1.2}
  # At rest at phi_stop = 1.2 - 0.03 = 1.17 rad, within the notch's breakaway deflection
  # (15 Nm / 1500 Nm/rad = 0.01 rad).
  - {kind: final_angle, min: 1.16, max: 1.2}
  - {kind: latched, value: false, by: 0.0}
