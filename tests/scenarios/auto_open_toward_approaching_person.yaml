schema: activedoor.scenario/1
name: auto_open_toward_approaching_person
description: "Automatic opening while a person walks towards the door at 0.1 m/s: the door anticipates the shrinking phi_obs and comes to rest short of it, without braking harder at each new value."
source: "5.2.3.2, 3.3.1 (pedestrian-speed objects), 3.3.3.1"
# The person walks towards the car's side; from 0.41 s on it is within the door's reach
# (phi_obs 0.92 rad, before that 1.2 rad: fully open) and the collision check renews phi_obs
# every 100 ms, 8-12 mrad less each time. The door opens at 0.6 rad/s towards it. The run ends at 2.2 s, before the person reaches the resting door
# (phi_obs passes its angle at ~2.4 s). scenario_test.cc checks the drive torque and that the
# door never passes the phi_obs published at the time.
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
# Ground truth: on the array's echoes (a range each, placed on the sensor's axis, refreshed
# every 20 ms) the opening door keeps only 12 mm from the approaching person instead of 30 mm.
simulation: {duration: 2.2, step: 0.001, seed: 23, ground_truth_obstacles: true}
obstacles:
  - {name: person, type: cylinder, center: [1.6, -2.2, -0.35], radius: 0.2, height: 1.8, velocity: [0, 0.1, 0]}
commands:
  - {at: 0.3, signal: AO}
expect:
  - {kind: mode_sequence, modes: [READY, AUTO_OPEN]}
  # As behind the receding person: phi_obs keeps 0.03 m, the door stays below phi_obs.
  - {kind: min_clearance, value: 0.03}
