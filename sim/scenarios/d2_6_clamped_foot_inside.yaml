# Thesis App. D.2.2 (Scenario 6): clamping of a foot inside the car, resting on the sill in
# the door opening; the closing door meets it at phi = 0.135 rad. Shoe and foot: 20 N/mm
# (assumption).
schema: activedoor.scenario/1
name: clamped_foot_inside
description: Automatic closing onto a foot on the sill; clamping protection.
source: "App. D.2.2, Scenario 6"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  actuator: spindle_actuator.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.8, latched: false}
# Ground truth: the foot rests on the sill inside the car, behind the ultrasonic array (on the
# door's outer skin, looking outward); only a sensor that watches the gap would see it.
simulation: {duration: 6.0, step: 0.001, seed: 6, ground_truth_obstacles: true}
obstacles:
  - {name: foot, type: box, center: [1.42, -0.74, -0.15], size: [0.26, 0.10, 0.12], stiffness: 20000}
commands:
  - {at: 0.2, signal: AC}
expect:
  - {kind: max_clamping_force, value: 100, obstacle: foot}
  - {kind: latched, value: false, by: 6.0}
  - {kind: final_angle, min: 0.10, max: 1.2}
