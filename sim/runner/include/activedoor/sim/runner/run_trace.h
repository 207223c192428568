// What a scenario run records every simulation step: the door's true state and the forces on
// it beside what the control stack believed and did. Expectations and plots are computed
// from it; trace.csv in the run folder holds it.
#pragma once

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace activedoor::sim {

// Door modes in DoorModeState order (idl/door_mode.idl) without MODE_; -1 before the first.
const char* ModeName(int mode);
int ModeFromName(const std::string& name);  // -1 if unknown

struct TraceSample {
  double t = 0.0;             // [s]
  double angle = 0.0;         // [rad] true door angle
  double velocity = 0.0;      // [rad/s]
  double acceleration = 0.0;  // [rad/s^2]
  bool latched = false;
  double user_torque = 0.0;      // [N m] the user's hand about the hinge
  double contact_force = 0.0;    // [N] the hand's force (touch sensor)
  double obstacle_torque = 0.0;  // [N m] reaction of a clamped body part
  double clamping_force = 0.0;   // [N] on the clamped body part
  double drive_torque = 0.0;     // [N m] the drive applies (after its own timeout)
  bool drive_enabled = false;
  bool brake_released = false;
  bool gate_blocked = false;       // the hal's safety gate blocks (actuator_status)
  double gravity_torque = 0.0;     // [N m]
  double estimate_angle = 0.0;     // [rad] door_estimate
  double estimate_velocity = 0.0;  // [rad/s]
  double external_torque = 0.0;    // [N m] observer
  int mode = -1;                   // door_mode state
  double target = NAN;             // [rad] door_mode target_position (NaN: none)
  double phi_obs = 0.0;            // [rad] largest collision-free opening published
  double clearance = 0.0;          // [m] door to the nearest rigid obstacle (inf: none)
};

struct ModeChange {
  double t = 0.0;  // [s]
  int from = -1;
  int to = -1;
};

struct RunTrace {
  std::vector<TraceSample> samples;
  std::vector<ModeChange> modes;
  std::vector<double> fault_times;  // [s] injected faults
  // The world and the hal share a clock (the in-process bus of a lock-step run). On a real bus
  // the hal runs on its own cycle: the world sees each of its reactions up to one step late.
  bool hal_in_step = true;

  void WriteCsv(std::ostream& out) const;
};

}  // namespace activedoor::sim
