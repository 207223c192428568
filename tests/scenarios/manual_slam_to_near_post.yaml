schema: activedoor.scenario/1
name: manual_slam_to_near_post
description: "A user slams the door towards a post close by (90 N until 0.4 rad); the stop brakes at the drive's limit from the moment it can no longer stop the door at its comfort deceleration, the user's push still carries it beyond phi_obs. Once he lets go nothing moves the door towards closed: it is not carried into the lock."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 34}
obstacles:
  # As manual_pushed_past_post_let_go: phi_obs = 0.554 rad.
  - {name: post, type: cylinder, center: [1.455, -1.494, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.4}
expect:
  - {kind: reaches_speed, value: 1.6}
  - {kind: latched, value: false, by: 0.0}
