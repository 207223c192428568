# Thesis App. D.2.2 (Scenario 5): clamping of the user's hand outside the car. The fingers
# reach round the B-pillar into the gap behind the door's rear edge; the closing door meets
# them at phi = 0.143 rad. The hand is compliant (10 N/mm, assumption after pinch-test
# springs); the clamping force stays below 50 N (assumption, as clamping_stop_and_reverse of
# tests/scenarios, the same fingers at the same place). The power-window limit of 100 N would
# not tell protection from none here: without the clamping warning the door presses the
# fingers with at most ~70 N (its torque is limited, and motion control's tracking-error fault
# switches the drive off), so only a limit below that proves the protection.
schema: activedoor.scenario/1
name: clamped_hand_outside
description: Automatic closing with fingers in the B-pillar gap; clamping protection.
source: "App. D.2.2, Scenario 5"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  actuator: spindle_actuator.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.9, latched: false}
# Ground truth: the hand lies in the gap between the closing edge and the B-pillar, behind the
# ultrasonic array (on the door's outer skin, looking outward); only a sensor that watches the
# gap would see it.
simulation: {duration: 6.0, step: 0.001, seed: 5, ground_truth_obstacles: true}
obstacles:
  - {name: hand, type: box, center: [2.045, -0.84, 0.60], size: [0.05, 0.12, 0.09], stiffness: 10000}
commands:
  - {at: 0.2, signal: AC}
expect:
  - {kind: max_clamping_force, value: 50, obstacle: hand}
  - {kind: latched, value: false, by: 6.0}
  - {kind: final_angle, min: 0.10, max: 1.2}
