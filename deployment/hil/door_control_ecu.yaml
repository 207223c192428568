# deployment/door_control_ecu.yaml for the UML rig (see door_hal_ecu.yaml here): the estimate
# may pause for 10 periods before it counts as lost.
ecu: door_control_ecu
door: front_left
binding: fastdds
domain: 42
qos_profiles: qos_profiles.yaml
# The rig's processes stand for separate ECUs, which meet over the network: UDP only.
same_host_transport: udp
components:
  - name: estimator
    type: door.state_estimation
    parameters:
      max_gap: 0.1
      potentiometer_timeout: 0.1
      actuator_status_timeout: 0.1
  - name: collision
    type: perception.collision
    parameters:
      # The array reports every 20 ms here too, and a report may come a few 10 ms steps late
      # in the guest: 10 reports before the obstacles count as unknown.
      obstacle_timeout: 0.2
  - name: state_machine
    type: door.state_machine
    parameters:
      max_opening: 1.15
      estimate_timeout: 0.1
  - name: motion_control
    type: door.motion_control
  - name: impedance_control
    type: door.impedance_control
    parameters:
      max_gap: 0.1
      force_sensor_timeout: 0.05
      # From the door's motion to the drive's full torque at 100 Hz: the sensor frame waits for
      # the world's step (10 ms), the hal's and the controller's cycles (10 ms each), and the
      # gate ramps to 50 N m in 25 ms (12.5 ms on average): 42.5 ms, against 15 ms at 1 kHz;
      # and a world step inside the UML guest is now and then 10-20 ms late.
      stop_brake_dead_time: 0.06
      # The haptic collision rendering closes its spring and wall over the same ~40 ms: a
      # wall of K = k_w l^2 on the 14.4 kg m^2 door rings unless sqrt(K / J) t_d stays well
      # below 1 (2000 N/m at 1 m: 0.47), and a damping b t_d / J must stay below ~0.5.
      collision_wall_stiffness: 2000
      collision_wall_damping: 100
      collision_zone_damping: 100
      # A check comes a few 10 ms steps late now and then in the guest, as the obstacles do.
      collision_timeout: 0.2
  - name: obstacle_detection
    type: perception.obstacle_detection
    parameters:
      # The hal's sensor_frame comes every 10 ms here, a few ms late now and then in the guest:
      # 5 periods before the door angle counts as unknown.
      angle_timeout: 50
