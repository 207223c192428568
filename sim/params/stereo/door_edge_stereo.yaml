%YAML:1.0
---
# Stereo head on the inner side of the driver's door near its rear edge, looking into the
# closing gap (thesis 5.1: the second camera detects clamping; App. D.2.2). A rectified pair,
# assumption: VGA, 93 deg horizontal field of view, 4 cm baseline for the short range
# (f B = 12 px m: 64 disparities reach down to 0.19 m). Pose in the door frame: 1.22 m behind
# the hinge, 2 cm inboard of the trim, 50 cm above the lower hinge; optical axis inboard,
# towards the hinge and down (direction (-0.45, 1.0, -0.55)), so it sees the B-pillar, the
# sill and the door opening while the door closes.
name: door_edge
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [300.0, 0.0, 319.5, 0.0, 300.0, 239.5, 0.0, 0.0, 1.0]
distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
baseline: 0.04
mount: door
mount_rotation: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 0.911922,  0.183977, -0.366813,
          0.410365, -0.408839,  0.815139,
          0.000000, -0.893870, -0.448327]
mount_translation: [1.22, 0.17, 0.50]
hinge_lower: [0.6931, -0.8578, 0.1375]
hinge_upper: [0.6959, -0.8495, 0.4574]
