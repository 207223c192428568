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
  double obstacle_torque = 0.0;  // [N m] of every obstacle the door touches, about the hinge
  double clamping_force = 0.0;   // [N] the largest on a compliant obstacle (a body part)
  double obstacle_force = 0.0;   // [N] the largest normal force of a rigid obstacle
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

// The door touching an obstacle after it was clear of it.
struct Impact {
  int obstacle = -1;          // index into RunTrace::obstacles
  double t = 0.0;             // [s] end of the step in which the contact began
  double speed = 0.0;         // [rad/s] |phi_dot| at the start of that step
  double normal_speed = 0.0;  // [m/s] speed of the contact point into the obstacle
};

// One obstacle of the scene as the trace names it.
struct TracedObstacle {
  std::string name;
  bool rigid = true;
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
  // Per obstacle and sample (row-major: sample * obstacles.size() + obstacle): the door's gap
  // to it [m] (< 0: penetration) and its normal force on the door [N], the largest over the
  // step's sub-steps.
  std::vector<TracedObstacle> obstacles;
  std::vector<double> obstacle_gaps;
  std::vector<double> obstacle_forces;
  std::vector<Impact> impacts;
  // What the world had to decide during the run that the report must say (e.g. a move_to
  // that timed out), one line each.
  std::vector<std::string> notes;
  // The world and the hal share a clock (the in-process bus of a lock-step run). On a real bus
  // the hal runs on its own cycle: the world sees each of its reactions up to one step late.
  bool hal_in_step = true;

  // Whether the per-obstacle series cover every sample.
  bool PerObstacle() const {
    return obstacle_gaps.size() == samples.size() * obstacles.size() &&
           obstacle_forces.size() == obstacle_gaps.size();
  }
  double Gap(std::size_t sample, std::size_t obstacle) const {
    return obstacle_gaps[sample * obstacles.size() + obstacle];
  }
  double Force(std::size_t sample, std::size_t obstacle) const {
    return obstacle_forces[sample * obstacles.size() + obstacle];
  }

  // One header line naming every column with its unit, then one row per sample with a value
  // for each: the sample's fields, then gap_<obstacle>_m and force_<obstacle>_N per obstacle.
  void WriteCsv(std::ostream& out) const;
};

}  // namespace activedoor::sim
