schema: activedoor.scenario/1
name: auto_open_behind_receding_person
description: "Automatic opening while a person beside the door walks away from the car at 0.1 m/s: the door follows the growing phi_obs smoothly, without stopping on each of its values."
source: "5.2.3.2, 3.3.1 (pedestrian-speed objects), 3.3.3"
# The person stands in the door's sweep (phi_obs 0.42 rad) and walks away along -y; the
# collision check renews phi_obs every 100 ms, 6-10 mrad further each time (0.06-0.1 rad/s as
# the geometry goes). The run ends while the door still follows (phi_obs 0.81 rad at 5.5 s). scenario_test.cc checks the
# trace for stop-go and for the drive torque the trajectory limits allow.
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 5.5, step: 0.001, seed: 22}
obstacles:
  - {name: person, type: cylinder, center: [1.6, -1.55, -0.35], radius: 0.2, height: 1.8, velocity: [0, -0.1, 0]}
commands:
  - {at: 0.3, signal: AO}
expect:
  - {kind: mode_sequence, modes: [READY, AUTO_OPEN]}
  # phi_obs keeps the 0.03 m collision margin; the reference stays 5 mrad below phi_obs and
  # the door overshoots its reference by < 2.7 mrad (motion_control's obstacle_margin), so the
  # door never comes closer to the person than that margin.
  - {kind: min_clearance, value: 0.03}
  # It did follow, and stayed behind: phi_obs is 0.81 rad at the end, less the 5 mrad margin
  # 0.805. The follow zone behind the bound is 0.08^2/2 + 0.08 * 0.15 = 0.015 rad deep, and the
  # door trails its entry by what the bound gained while the door slowed from 0.6 rad/s to
  # the person's pace (1 s at ~0.5 rad/s^2, 0.08 rad): at least 0.71.
  - {kind: final_angle, min: 0.71, max: 0.805}
