# deployment/door_hal_ecu.yaml for the vcan sandbox's User-Mode Linux: one CPU on which every
# system call traps into the UML kernel (~60 us), where the 1 kHz door does not fit in real time.
# The door runs at 100 Hz and every freshness limit is scaled to it: a stale command is 5 periods;
# a stale sensor frame 1.8 (1.5 at 1 kHz), since the world's 10 ms steps jitter by a few ms in
# the guest, and a gap under 2 periods still blocks the gate within 2 cycles. Paired with
# door_control_ecu.yaml and sim_world.yaml here.
ecu: door_hal_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
# The rig's processes stand for separate ECUs, which meet over the network: UDP only.
same_host_transport: udp
components:
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: vcan0
      control_period: 10000
      sensor_timeout: 18
      command_timeout: 50
      slow_frame_timeout_cycles: 25
