// Danger levels of the staged collision avoidance (thesis 4.1.5.2): three clearances around
// each obstacle, outermost first — a damping zone (one-sided damping), a repulsive spring, and
// a stiff virtual wall — plus contact. Each clearance grows by the speed-dependent stopping
// margin of Eq. (3.9): the door still travels t_del * qdot during the loop's dead time, then
// qdot^2 / (2 qddot_max) while it brakes at its largest deceleration.
#pragma once

#include <string_view>

#include "activedoor/runtime/result.h"

namespace activedoor::collision {

enum class DangerLevel { kNone, kDamping, kRepulsiveSpring, kStiffWall, kCollision };
std::string_view ToString(DangerLevel level);

struct DangerParams {
  double damping_clearance = 0.15;  // [m] outermost zone (assumption, sized to a door edge)
  double spring_clearance = 0.08;   // [m]
  double wall_clearance = 0.03;     // [m] innermost zone
  // [s] Dead time of the avoidance loop, Eq. (3.11): door state straight to the collision check,
  // 2 t_UDP + t_coll + t_act = 13 ms (75 ms when it waits for the camera, Eq. (3.10)).
  double dead_time = 0.013;
  double max_deceleration = 10.0;  // [rad/s^2] qddot_max the actuator can brake with (assumption)

  // Clearances descending and positive, dead time >= 0, deceleration > 0; the error names the
  // key and value.
  runtime::Status Validate() const;
};

// [rad] Eq. (3.9) for the joint speed |qdot| [rad/s]: t_del |qdot| + qdot^2 / (2 qddot_max).
double StoppingAngle(const DangerParams& p, double joint_speed);

// The level for a gap `distance` [m] (< 0: penetration) given the stopping `margin` [m] that
// applies to it. Every boundary belongs to the more dangerous side: an obstacle exactly at a
// clearance is inside it, never "free".
DangerLevel Classify(const DangerParams& p, double distance, double margin);

}  // namespace activedoor::collision
