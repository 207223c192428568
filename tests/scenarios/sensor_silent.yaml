schema: activedoor.scenario/1
name: sensor_silent
description: "The sensor node stops sending during an automatic opening: the drive is off and braked within 2 control cycles and the door enters its safe state."
source: "5.2.3.4"
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.05, latched: false}
simulation: {duration: 2.0, step: 0.001, seed: 19}
commands:
  - {at: 0.3, signal: AO}
faults:
  - {at: 1.0, kind: sensor_silent}
expect:
  - {kind: safe_state_within, cycles: 2}
