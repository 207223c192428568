schema: activedoor.scenario/1
name: contact_slam_into_near_post
description: "A user flings the door at a post close to it; the 50 N m drive cannot stop it in time, the door hits the post and stays in front of it."
source: "3.3, 5.2.4.3"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.02, latched: false}
simulation: {duration: 3.0, step: 0.001, seed: 21}
obstacles:
  # 1.28 m from the hinge on the 0.6 rad line: the door panel first touches it at 0.514 rad.
  - {name: post, type: cylinder, center: [1.749, -1.581, -0.35], radius: 0.08, height: 4.0}
user:
  - {at: 0.2, action: push, force: 90, release_angle: 0.45}
expect:
  - {kind: reaches_speed, value: 1.5}
  # Solid contact: the door stops at the post. At 2 rad/s all kinetic energy goes into the
  # contact spring within w sqrt(I / k) = 7.6 mm (contact_stiffness 1e6 N/m, I = 14.4 kg m^2),
  # 6 mrad at the post's lever; 0.01 rad beyond the first touch bounds it with room to spare.
  # Without contact the door swings through the post.
  - {kind: max_angle, value: 0.524}
