%YAML:1.0
---
# Stereo head on top of the driver's door mirror, watching the door's swept area (thesis 5.1,
# App. D.2.1). A rectified pair, assumption: VGA, 80 deg horizontal field of view, 5 cm baseline
# (a compact head fits the mirror cap; f B = 19 px m puts 64 disparities at 0.30 m, nearer
# than the wall of App. D.2.1.1 comes into view).
# Mounted on the door, so it turns with it. Pose: optical centre 10 cm behind the hinge axis,
# 15 cm outboard, 45 cm above the lower hinge; optical axis rearward, outboard and 31 deg down
# (direction (0.66, -0.49, -0.49) in the door frame), image rows horizontal.
name: mirror
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [380.0, 0.0, 319.5, 0.0, 380.0, 239.5, 0.0, 0.0, 1.0]
distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
baseline: 0.05
mount: door
# Columns: the camera's x (right), y (down), z (optical axis) in the door frame.
mount_rotation: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [-0.596100, -0.411114, 0.689674,
         -0.802910,  0.305221, -0.512030,
          0.000000, -0.858967, -0.512030]
mount_translation: [0.10, -0.15, 0.45]
hinge_lower: [0.6931, -0.8578, 0.1375]
hinge_upper: [0.6959, -0.8495, 0.4574]
