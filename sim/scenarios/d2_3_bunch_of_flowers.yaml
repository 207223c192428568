# Thesis App. D.2.1.3, Fig. D.4 (Scenario 3): an obstacle of complex shape, e.g. a bunch of
# flowers: blossoms as spheres on a thin stem. First contact at phi = 0.344 rad.
schema: activedoor.scenario/1
name: bunch_of_flowers
description: Automatic opening towards an irregular, thin-stemmed obstacle.
source: "App. D.2.1.3, Fig. D.4"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  actuator: spindle_actuator.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.0, latched: true}
# Ground truth: the blossoms hang 0.6-0.8 m above the ultrasonic array, which sits along the
# door's lower edge and looks horizontally outward (15 deg half cone); it cannot see them, and
# on its echoes alone the door's upper part touches the blossoms (-1.1 mm at 0.345 rad).
simulation: {duration: 8.0, step: 0.001, seed: 3, ground_truth_obstacles: true}
obstacles:
  - {name: blossom_1, type: sphere, center: [1.45, -1.35, 0.60], radius: 0.12}
  - {name: blossom_2, type: sphere, center: [1.32, -1.30, 0.50], radius: 0.09}
  - {name: blossom_3, type: sphere, center: [1.55, -1.28, 0.45], radius: 0.08}
  - {name: blossom_4, type: sphere, center: [1.40, -1.45, 0.75], radius: 0.07}
  - {name: stem, type: cylinder, center: [1.45, -1.35, -0.35], radius: 0.02, height: 0.9}
commands:
  - {at: 0.5, signal: AO}
expect:
  - {kind: no_collision}
  - {kind: final_angle, min: 0.20, max: 0.344}
