schema: activedoor.scenario/1
name: emergency_stop_while_closing
description: "EMERGENCY during automatic closing: bang-bang stop, the door stays open."
source: "5.2.3.4"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 1.0, latched: false}
simulation: {duration: 3.0, step: 0.001, seed: 22}
commands:
  - {at: 0.3, signal: AC}
  - {at: 1.5, signal: EMERGENCY}
expect:
  - {kind: mode_sequence, modes: [AUTO_CLOSE, EMERGENCY_STOP, READY]}
  - {kind: latched, value: false, by: 3.0}
  # At 0.6 rad/s the closing door has come from 1.0 to about 0.5 rad by 1.5 s; the bang-bang
  # stop (50 N m on 14.4 kg m^2, 3.5 rad/s^2) takes v^2/2a = 0.05 rad plus the hal's torque ramp.
  - {kind: final_angle, min: 0.3, max: 0.8}
