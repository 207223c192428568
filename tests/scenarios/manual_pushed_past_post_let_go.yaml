schema: activedoor.scenario/1
name: manual_pushed_past_post_let_go
description: "A user pushes the door towards a post close by harder than the drive can brake (90 N until 0.3 rad); his fading push carries it about 0.1 rad past phi_obs, then nobody touches it. The door stop returns it slowly to just inside phi_obs and holds it there: it must not swing it back shut into the lock."
source: "5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 5.0, step: 0.001, seed: 31}
obstacles:
  # 1.0 m from the hinge at 0.7 rad: phi_obs = 0.554 rad with the 3 cm collision margin,
  # phi_stop = phi_obs - 0.03 = 0.524 rad.
  - {name: post, type: cylinder, center: [1.455, -1.494, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.3}
expect:
  - {kind: reaches_speed, value: 1.4}
  - {kind: latched, value: false, by: 0.0}
  # At rest between phi_stop less the farthest a rebound can carry it, and phi_obs. A rebound
  # (once the post is a physical contact) leaves the post no faster than the door met phi_obs
  # (~0.9 rad/s here), and the drive brakes it at >= (50 + 4 - 14) / 14.38 = 2.8 rad/s^2
  # (limit + hinge friction - detent) after the gate's 50 ms torque swing from -50 to +50 Nm:
  # 0.9^2 / 5.6 + 0.05 * 0.9 = 0.19 rad, so >= 0.524 - 0.19 = 0.33 rad. Without contact the
  # stop returns it at <= 0.1 rad/s and it rests at phi_stop.
  - {kind: final_angle, min: 0.33, max: 0.554}
