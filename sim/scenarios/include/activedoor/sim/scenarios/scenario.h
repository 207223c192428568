// A simulation scenario as data: door, car attitude, obstacles, user actions, commands and
// expectations over time. The YAML form and its schema: sim/scenarios/README.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "activedoor/sim/user/force_profile.h"
#include "activedoor/sim/vehicle_inclination.h"

namespace activedoor::sim {

enum class DoorKind { kSwing, kTwoLink, kPivotableSliding };

struct ScenarioDoor {
  DoorKind kind = DoorKind::kSwing;
  std::string params_path;    // resolved against the parameter directory
  std::string actuator_path;  // swing door only: the spindle or damper file named; empty: none
  // door.actuator: none — a passive door without any drive (swing door only): the door moves
  // under the user, gravity and obstacles alone (see sim/scenarios/README.md).
  bool passive = false;
  std::string geometry_path;   // door hull and body boxes
  double initial_angle = 0.0;  // [rad] swing door
  bool initially_latched = false;
  Eigen::Vector2d initial_joints = Eigen::Vector2d::Zero();  // [rad] or [m] two-DOF doors
};

enum class ObstacleShape { kBox, kCylinder, kSphere };

// In the car frame of Tab. B.1 (x rearward, y right, z up) [m].
struct Obstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // box/sphere centre, cylinder base centre
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // box edge lengths
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // box axes
  double radius = 0.0;                                     // sphere, cylinder (vertical axis)
  double height = 0.0;                                     // cylinder
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // [m/s] slowly moving obstacles
  double stiffness = 0.0;  // [N/m] 0: rigid; > 0: a body part that can be clamped
};

enum class UserActionKind { kPush, kMoveTo, kRelease, kProfile, kTouch };

struct UserAction {
  double at = 0.0;  // [s]
  UserActionKind kind = UserActionKind::kRelease;
  // [m] interaction point, hinge to hand: push, move_to and a swing door's profile. Never
  // farther from the hinge axis than the door reaches (the loader checks it).
  double lever = 1.1;
  double force = 0.0;          // [N] push: tangential, opening positive
  double release_angle = 0.0;  // [rad] push: let go when passed
  double target = 0.0;         // [rad] move_to (swing door)
  double duration = 0.0;       // [s] touch
  std::vector<ForceKey> keys;  // profile, swing door: tangential force at `lever`
  // profile, two-DOF doors: force at the handle in the car frame, (t, f_x, f_y) per key.
  std::vector<Eigen::Vector3d> planar_keys;
};

// The user-control signals of Tab. 5.4.
enum class DoorSignal { kAutoOpen, kAutoClose, kAutoPushOpen, kAutoPushClose, kEmergency };

struct Command {
  double at = 0.0;  // [s]
  DoorSignal signal = DoorSignal::kAutoOpen;
  double duration = 0.0;  // [s] how long APO / APC are held (their release gives Push Stop)
  bool has_goal = false;  // two-DOF doors: the open configuration to plan to
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

enum class ExpectationKind {
  kNoCollision,       // no door/obstacle penetration at any time
  kMinClearance,      // closest door-obstacle distance stays >= value [m]
  kFinalAngle,        // swing door angle in [min, max] at the end [rad]
  kFinalJoints,       // two-DOF joints in [min_joints, max_joints] at the end
  kLatched,           // the door is latched (value 1) or not (value 0) from time `by` on
  kMaxClampingForce,  // force on compliant obstacles stays <= value [N]
  kMaxSpeed,          // |phi_dot| (swing) stays <= value [rad/s]
  kMaxAngle,          // swing door angle stays <= value [rad]
  kModeSequence,      // the door modes `modes` are entered in this order (others may lie between)
  kLatchSpeed,        // the door latches, closing at a speed in [min, max] [rad/s]
  kSafeStateWithin,   // the hal's gate blocks at most value control cycles (simulation steps)
                      // after the first injected fault, the drive one frame later, and the door
                      // mode reaches SAFE_STATE
  kOpeningLimit,      // automatic opening stops at min(target, phi_obs): never beyond it by more
                      // than value [rad], and ends no more than 1 deg short of it
  kReachesSpeed,      // |phi_dot| reaches value [rad/s] at some time (the scene did what it says)
  kAngleDrift,        // from `by` on the angle stays within value [rad] of its angle at `by`
  kWithinPhiObs,      // the angle never exceeds the phi_obs in force (expectations.h) + value
  kMaxImpactSpeed,    // |phi_dot| when the door touches a rigid obstacle stays <= value [rad/s]
  kMaxContactForce,   // the normal force of a rigid obstacle on the door stays <= value [N]
};

struct Expectation {
  ExpectationKind kind = ExpectationKind::kNoCollision;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
  Eigen::Vector2d min_joints = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_joints = Eigen::Vector2d::Zero();
  double by = 0.0;                 // [s]
  std::string obstacle;            // optional: restrict to one obstacle
  std::vector<std::string> modes;  // kModeSequence: DoorModeState names without MODE_
};

// Faults injected into the simulated door ECUs.
enum class FaultKind {
  kSensorSilent,  // the sensor node stops sending
  kSensorBadCrc,  // the sensor node's frames carry a wrong CRC
};

struct FaultInjection {
  double at = 0.0;  // [s]
  FaultKind kind = FaultKind::kSensorSilent;
};

struct Scenario {
  std::string file;
  std::string name;
  std::string description;
  std::string source;  // where in the thesis the scene comes from
  ScenarioDoor door;
  VehicleInclination vehicle;
  double duration = 0.0;  // [s]
  double step = 1e-3;     // [s]
  std::uint64_t seed = 1;
  // The world also publishes the true obstacles as obstacle_set (source SIMULATION): for a scene
  // whose obstacles the door's sensors cannot see; the scenario says why in a comment.
  bool ground_truth_obstacles = false;
  std::vector<Obstacle> obstacles;
  std::vector<UserAction> user;
  std::vector<Command> commands;
  std::vector<Expectation> expectations;
  std::vector<FaultInjection> faults;
  std::string profile;  // user profile of manual operation (Tab. 5.5); empty: the default
};

const char* ToString(DoorKind kind);
const char* ToString(DoorSignal signal);
const char* ToString(FaultKind kind);

}  // namespace activedoor::sim
