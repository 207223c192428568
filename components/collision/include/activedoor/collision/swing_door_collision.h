// Collision checking of a 1-DOF swing door once per control cycle: the door hull at the current
// angle against the obstacle set (nearest points, penetration, danger level per obstacle), the
// largest collision-free angle phi_obs in the direction of motion, and the clamping check of
// an obstacle in the closing gap between door and body. A thin component calls SetObstacles()
// when an ObstacleSet arrives and Check() every cycle with the door estimate.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/collision/collision_scene.h"
#include "activedoor/collision/danger_levels.h"
#include "activedoor/collision/door_hull.h"
#include "activedoor/runtime/result.h"

namespace activedoor::collision {

enum class ClampingZone { kClosingEdgeOutside, kSillInside, kHingeSide };
enum class ClampingLevel { kNone, kWarning, kStop };

struct ClampingParams {
  double body_proximity = 0.10;    // [m] an obstacle this close to a body box is "in the gap"
  double warning_gap = 0.20;       // [m] door-to-object gap that warns (plus the stopping margin)
  double stop_gap = 0.05;          // [m] gap that stops the closing motion (plus the margin)
  double hinge_side_lever = 0.35;  // [m] objects nearer the hinge axis are on the hinge side
  double sill_band = 0.12;  // [m] objects this far above the door's lower edge are at the sill
};

struct SwingDoorCollisionParams {
  Eigen::Vector3d hinge_lower = Eigen::Vector3d::Zero();  // [m] car frame, door-frame origin
  Eigen::Vector3d hinge_upper = Eigen::Vector3d::UnitZ();
  double closed_angle = 0.0;     // [rad] the joint range phi_obs is searched in
  double open_angle = 1.2;       // [rad]
  double free_clearance = 0.0;   // [m] phi_obs is where the door comes this close
  double extra_inflation = 0.0;  // [m] added to every obstacle
  DangerParams danger;
  ClampingParams clamping;

  runtime::Status Validate() const;
};

struct SwingDoorState {
  double angle = 0.0;     // [rad]
  double velocity = 0.0;  // [rad/s]
  // +1 opening, -1 closing; 0: from the sign of the velocity (opening when at rest).
  int direction = 0;
};

struct ObstacleDanger {
  Proximity proximity;
  double closing_speed = 0.0;  // [m/s] of the door's nearest point towards it, < 0: receding
  double margin = 0.0;         // [m] the stopping margin applied (0 when receding)
  DangerLevel level = DangerLevel::kNone;
};

struct ClampingAlert {
  ClampingLevel level = ClampingLevel::kNone;
  ClampingZone zone = ClampingZone::kClosingEdgeOutside;
  std::string body_part;  // the body box the object is next to
  std::uint32_t obstacle_id = 0;
  double gap = 0.0;            // [m] door to object
  double closing_speed = 0.0;  // [m/s] of the door's nearest point towards the object
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // [m] object's nearest point, car frame
  float confidence = 0.0F;
};

// What one cycle's check decides (as the thesis' Alg. 1, the worst collision state, not a list
// of every obstacle in the zones: the bounds of CollisionScene spare the narrow phase for every
// obstacle that cannot change these answers, which is most of a dense set).
struct SwingDoorCollisionReport {
  Proximity nearest;                       // nearest obstacle overall (obstacle -1: none)
  DangerLevel level = DangerLevel::kNone;  // the worst level of any obstacle
  // The obstacle that sets `level`: the nearest of those at that level (lowest index among
  // equals); proximity.obstacle -1 when no obstacle is in a zone.
  ObstacleDanger worst;
  int direction = 1;     // the direction phi_obs was searched in
  double phi_obs = 0.0;  // [rad] largest collision-free angle in `direction` (within the range)
  double time_to_collision = -1.0;  // [s] to phi_obs at the current speed, < 0: not approaching
  std::optional<ClampingAlert> clamping;  // the most urgent, when closing
};

class SwingDoorCollision {
 public:
  static runtime::Expected<SwingDoorCollision> Create(DoorCollisionGeometry geometry,
                                                      const SwingDoorCollisionParams& params);

  void SetObstacles(const std::vector<Obstacle>& obstacles);
  SwingDoorCollisionReport Check(const SwingDoorState& state) const;

  // The door frame in the car frame at `angle` (sim/door_pose.h's convention).
  Eigen::Isometry3d DoorPose(double angle) const;
  // [m] Longest lever of the hull about the hinge axis: no door point moves faster than
  // max_lever * |qdot|.
  double max_lever() const { return max_lever_; }
  const CollisionScene& scene() const { return scene_; }
  const SwingDoorCollisionParams& params() const { return params_; }

 private:
  SwingDoorCollision(DoorCollisionGeometry geometry, const SwingDoorCollisionParams& params);

  struct BodyNeighbour {
    int obstacle = -1;
    int box = -1;
  };
  std::optional<ClampingAlert> CheckClamping(const SwingDoorState& state,
                                             const Eigen::Isometry3d& pose,
                                             const std::vector<double>& bounds) const;
  ObstacleDanger Danger(const Proximity& p, double velocity, double margin) const;

  SwingDoorCollisionParams params_;
  DoorCollisionGeometry geometry_;
  CollisionScene scene_;
  Eigen::Vector3d axis_;
  double max_lever_ = 0.0;
  double hull_min_z_ = 0.0;
  std::vector<BodyNeighbour> near_body_;  // obstacles next to the body, found in SetObstacles
};

}  // namespace activedoor::collision
