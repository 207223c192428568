// perception.collision: the door's collision check on sensed obstacles (thesis 3.3, 4.1.5.2).
// Binds SwingDoorCollision to topics:
//   in   obstacle_set     (control)  merged by source (ObstacleSources): each source's newest
//                                    set, dropped after obstacle_timeout
//   in   door_estimate    (control)  angle and velocity; one check per `period`
//   out  collision_state  (control)  phi_obs (max_collision_free_position[0], searched in the
//                                    opening direction), danger level and avoidance zone,
//                                    the nearest obstacle with its source, time to collision
//   out  clamping_warning (control)  while the door closes: body part, gap, closing speed
//
// Danger levels of the library map onto the topic's as: damping and repulsive spring ->
// DANGER_WARNING, stiff wall -> DANGER_STOP, contact -> DANGER_COLLISION; `zone` carries the
// library's level itself for manual operation.
//
// Missing data is not free space. Until a first obstacle_set arrives, and whenever none came
// within obstacle_timeout, the surroundings are unknown: collision_state says
// obstacles_known = false, DANGER_STOP, ZONE_UNKNOWN and phi_obs = the door's current angle
// (no further opening), and a closing door gets a CLAMP_LEVEL_WARNING (body part "unknown",
// gap 0), so the state machine stops automatic motion and the impedance law holds a door stop
// where the door stands. The same holds while door_estimate is invalid (the door's pose is
// unknown). Fault kFaultObstaclesStale on component_health while it lasts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "activedoor/collision/obstacle_sources.h"
#include "activedoor/collision/swing_door_collision.h"
#include "activedoor/msg/clamping_warning.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::collision {

class CollisionComponent final : public runtime::Component {
 public:
  explicit CollisionComponent(runtime::ComponentContext context);

  static constexpr std::uint32_t kFaultObstaclesStale = 1;

 private:
  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;
  void OnObstacles(const msg::ObstacleSet& set);
  void OnEstimate(const msg::DoorEstimate& estimate);
  void PublishKnown(const msg::DoorEstimate& estimate, const SwingDoorState& door);
  void PublishUnknown(const msg::DoorEstimate& estimate, double angle, double velocity);
  void WatchFreshness(bool known);
  double PublishedPhiObs(double phi_obs) const;

  // clang-format off
  runtime::Parameter<std::string> geometry_path_{*this, {.name = "geometry",
      .default_value = std::string(ACTIVEDOOR_DEFAULT_DOOR_GEOMETRY),
      .description = "door geometry file (schema activedoor.sim.door_geometry/1): hull, body"}};
  runtime::Parameter<std::string> hinge_axis_{*this, {.name = "hinge_axis", .unit = "m",
      .default_value = std::string("0.6931 -0.8578 0.1375 0.6959 -0.8495 0.4574"),
      .description = "lower and upper hinge point in the car frame (Tab. B.1), 6 numbers"}};
  runtime::Parameter<double> open_angle_{*this, {.name = "open_angle", .unit = "rad",
      .default_value = 1.2, .min = 0.1, .max = 1.5,
      .description = "largest opening: phi_obs without obstacles"}};
  runtime::Parameter<double> free_clearance_{*this, {.name = "free_clearance", .unit = "m",
      .default_value = 0.03, .min = 0.0, .max = 0.5,
      .description = "phi_obs is where the door hull comes this close to an obstacle"}};
  runtime::Parameter<double> phi_obs_resolution_{*this, {.name = "phi_obs_resolution",
      .unit = "rad", .default_value = 0.002, .min = 0.0, .max = 0.05,
      .description = "phi_obs is floored to this step (the world's sweep has 2 mrad)"}};
  runtime::Parameter<double> extra_inflation_{*this, {.name = "extra_inflation", .unit = "m",
      .default_value = 0.015, .min = 0.0, .max = 0.5,
      .description = "added to every obstacle on top of its detector's sizing: the array "
                     "reports a range only and the hal places it on the sensor's axis"}};
  runtime::Parameter<double> period_{*this, {.name = "period", .unit = "s",
      .default_value = 0.01, .min = 0.0, .max = 0.1,
      .description = "one check per this much door_estimate time; 0: every estimate"}};
  runtime::Parameter<double> obstacle_timeout_{*this, {.name = "obstacle_timeout", .unit = "s",
      .default_value = 0.1, .min = 0.001, .max = 2.0,
      .description = "a source's obstacles, and the topic, are stale after this (the array "
                     "reports every 20 ms)"}};
  runtime::Parameter<double> closing_speed_{*this, {.name = "closing_speed", .unit = "rad/s",
      .default_value = 0.01, .min = 0.0, .max = 1.0,
      .description = "the door closes (clamping is checked) below minus this speed"}};
  runtime::Parameter<double> damping_clearance_{*this, {.name = "damping_clearance",
      .unit = "m", .default_value = DangerParams{}.damping_clearance, .min = 0.0, .max = 2.0,
      .description = "outermost avoidance zone (plus the stopping margin, Eq. 3.9)"}};
  runtime::Parameter<double> spring_clearance_{*this, {.name = "spring_clearance",
      .unit = "m", .default_value = DangerParams{}.spring_clearance, .min = 0.0, .max = 2.0,
      .description = "repulsive spring zone (plus the stopping margin)"}};
  runtime::Parameter<double> wall_clearance_{*this, {.name = "wall_clearance",
      .unit = "m", .default_value = DangerParams{}.wall_clearance, .min = 0.0, .max = 2.0,
      .description = "stiff wall zone (plus the stopping margin): DANGER_STOP"}};
  runtime::Parameter<double> dead_time_{*this, {.name = "dead_time", .unit = "s",
      .default_value = DangerParams{}.dead_time, .min = 0.0, .max = 1.0,
      .description = "dead time of the avoidance loop, Eq. (3.11)"}};
  runtime::Parameter<double> max_deceleration_{*this, {.name = "max_deceleration",
      .unit = "rad/s^2", .default_value = DangerParams{}.max_deceleration, .min = 0.1,
      .max = 1000.0, .description = "deceleration the actuator brakes with, Eq. (3.9)"}};
  runtime::Parameter<double> clamping_warning_gap_{*this, {.name = "clamping_warning_gap",
      .unit = "m", .default_value = ClampingParams{}.warning_gap, .min = 0.0, .max = 1.0,
      .description = "door-to-object gap at a body part that warns (plus the margin)"}};
  runtime::Parameter<double> clamping_stop_gap_{*this, {.name = "clamping_stop_gap",
      .unit = "m", .default_value = ClampingParams{}.stop_gap, .min = 0.0, .max = 1.0,
      .description = "gap that stops the closing motion (plus the margin)"}};
  // clang-format on

  runtime::Input<msg::ObstacleSet> obstacles_{
      *this, "obstacle_set", "control", [this](const msg::ObstacleSet& s) { OnObstacles(s); }};
  runtime::Input<msg::DoorEstimate> estimate_{
      *this, "door_estimate", "control", [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
  runtime::Output<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Output<msg::ClampingWarning> clamping_{*this, "clamping_warning", "control"};

  std::optional<SwingDoorCollision> checker_;
  std::optional<ObstacleSources> sources_;
  std::optional<std::int64_t> last_check_slot_;  // stamp / period of the last check
  bool stale_reported_ = false;
  msg::CollisionState state_out_;
  msg::ClampingWarning clamping_out_;
};

}  // namespace activedoor::collision
