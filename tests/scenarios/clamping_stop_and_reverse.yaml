schema: activedoor.scenario/1
name: clamping_stop_and_reverse
description: "Automatic closing onto fingers in the B-pillar gap: the clamping warning stops the door and reverses it."
source: "5.2.3.1, App. D.2.2 Scenario 5"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.6, latched: false}
# Ground truth: the hand lies in the gap between the closing edge and the B-pillar, behind the
# ultrasonic array (on the door's outer skin, looking outward).
simulation: {duration: 5.0, step: 0.001, seed: 18, ground_truth_obstacles: true}
obstacles:
  - {name: hand, type: box, center: [2.045, -0.84, 0.60], size: [0.05, 0.12, 0.09], stiffness: 10000}
commands:
  - {at: 0.2, signal: AC}
expect:
  - {kind: mode_sequence, modes: [AUTO_CLOSE, REGULAR_STOP, AUTO_OPEN]}
  - {kind: max_clamping_force, value: 50, obstacle: hand}
  - {kind: latched, value: false, by: 5.0}
