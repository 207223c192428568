// door.impedance_control: manual, power-assisted operation (thesis 5.2.4-5.2.5). One
// actuator_command per door_estimate while door_mode.active_law is LAW_IMPEDANCE_CONTROL
// (READY and HAND_MODE), nothing otherwise; leaving the law forgets notch, stop and filter
// states, so the next activation starts from the door as it is.
//   in   door_estimate    (control) position, velocity, acceleration, inclination, and
//                                   external_torque (the observer's tau_ext, used by the
//                                   position_based_force_observer scheme)
//   in   door_mode        (state)   active_law selects this controller
//   in   user_command     (command) profile: a name of NamedUserProfiles(), or full values
//                                   (relative_mass > 0); all-zero/empty keeps the current one
//   in   collision_state  (control) max_collision_free_position[0] = phi_obs for the door stop;
//                                   zone, minimum_distance and the nearest points for the
//                                   haptic collision rendering (collision_rendering.h): the
//                                   repulsive force at the door's nearest point through the
//                                   Jacobian of the hinge (the model's hinge axis), its gap
//                                   carried forward from the angle the check placed the door
//                                   at (door_estimate_stamp_ns) to the angle now.
//                                   Unknown surroundings (obstacles_known false, ZONE_UNKNOWN),
//                                   a state missing, invalid (non-finite) or older than
//                                   collision_timeout of estimate time: as perception.collision
//                                   says for missing data, phi_obs = the door's angle (the stop
//                                   holds it against opening) and the rendering's damping of
//                                   every motion; nothing reads as free.
//   in   sensor_frame     (control) actuator_force[0] [N] (bit SENSOR_ACTUATOR_FORCE) times
//                                   dx/dphi = the measured actuator torque tau_a that the force
//                                   feedback schemes close on (force_feedback_pd,
//                                   position_based_force_feedback); no fresh valid reading: the
//                                   PD part is off (open loop) / the last command stands in
//   out  actuator_command (control) ACTUATOR_MODE_TORQUE, COMMAND_SOURCE_IMPEDANCE_CONTROL,
//                                   torque[0] [N m] about the hinge, torque_limit[0],
//                                   input_stamp_ns = the estimate's stamp; an invalid estimate
//                                   gives ACTUATOR_MODE_BRAKE with zero torque.
// The spindle motor current the command needs (inverse actuator model, 5.10) is computed every
// cycle and kept in last_output().expected_current: the drive ECU takes hinge torque and does
// its own current control, and ActuatorCommand has no field for it, so it is not published.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "activedoor/impedance_control/impedance_controller.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/user_command.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::impedance_control {

class ImpedanceControlComponent final : public runtime::Component {
 public:
  explicit ImpedanceControlComponent(runtime::ComponentContext context)
      : Component(std::move(context)) {}

  // For tests and diagnostics; empty before configure.
  const ImpedanceController* controller() const { return controller_ ? &*controller_ : nullptr; }
  const ControllerOutput& last_output() const { return last_; }

 private:
  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;
  void OnEstimate(const msg::DoorEstimate& estimate);
  void OnUserCommand(const msg::UserCommand& command);
  bool Active() const;
  std::optional<double> MeasuredActuatorTorque(double phi) const;
  // The collision_state usable for the estimate at `stamp` [ns] (nullptr: treat as unknown).
  const msg::CollisionState* FreshCollision(std::uint64_t stamp) const;
  double ObstaclePosition(const msg::CollisionState* collision, double phi) const;
  ObstacleProximity Proximity(const msg::CollisionState* collision, double phi);
  double AngleAt(std::uint64_t stamp, double fallback) const;
  void PublishBrake(const msg::DoorEstimate& estimate);

  // The parameter table keeps its compact layout (one schema entry per block).
  // clang-format off
  runtime::Parameter<std::string> scheme_{*this, {.name = "scheme",
      .default_value = std::string("force_feedback_pd"),
      .description = "open_loop_force | force_feedback_pd | position_based_force_feedback | "
                     "position_based_force_observer (thesis 5.2.5)"}};
  runtime::Parameter<std::string> profile_{*this, {.name = "profile",
      .default_value = std::string("default"),
      .description = "user profile at start: default, light, heavy, undamped, damped, "
                     "gentle_stop, no_notch (Tab. 5.5)"}};
  runtime::Parameter<double> torque_limit_{*this, {.name = "torque_limit", .unit = "N m",
      .default_value = 50.0, .min = 0.1, .max = 150.0,
      .description = "limit of the commanded hinge torque (also sent as torque_limit)"}};
  runtime::Parameter<double> inertia_compensation_{*this, {.name = "inertia_compensation",
      .unit = "1", .default_value = 0.4, .min = 0.0, .max = 0.9,
      .description = "fraction of the door inertia the feed-forward compensates (5.13)"}};
  runtime::Parameter<double> stiction_torque_{*this, {.name = "stiction_torque", .unit = "N m",
      .default_value = SyntheticDampingParams{}.stiction_torque, .min = 0.0, .max = 20.0,
      .description = "synthesized static friction of the synthetic damping below threshold"}};
  runtime::Parameter<double> damping_threshold_speed_{*this, {.name = "damping_threshold_speed",
      .unit = "rad/s", .default_value = SyntheticDampingParams{}.threshold_speed, .min = 1e-3,
      .max = 1.0, .description = "above this speed the damping is purely viscous (-d v)"}};
  runtime::Parameter<double> damping_slope_speed_{*this, {.name = "damping_slope_speed",
      .unit = "rad/s", .default_value = SyntheticDampingParams{}.slope_speed, .min = 1e-4,
      .max = 0.5, .description = "finite slope through zero speed (no chatter)"}};
  runtime::Parameter<double> notch_stiffness_{*this, {.name = "notch_stiffness",
      .unit = "N m/rad", .default_value = DoorNotchParams{}.stiffness, .min = 1.0, .max = 1e5,
      .description = "spring of the stepless door notch (5.18)"}};
  runtime::Parameter<double> notch_damping_{*this, {.name = "notch_damping", .unit = "N m s/rad",
      .default_value = DoorNotchParams{}.damping, .min = 0.0, .max = 1e4,
      .description = "damping of the stepless door notch"}};
  runtime::Parameter<double> notch_breakaway_torque_{*this, {.name = "notch_breakaway_torque",
      .unit = "N m", .default_value = DoorNotchParams{}.breakaway_torque, .min = 0.1, .max = 100.0,
      .description = "push that releases the notch; its holding torque then fades out"}};
  runtime::Parameter<double> notch_fade_distance_{*this, {.name = "notch_fade_distance",
      .unit = "rad", .default_value = DoorNotchParams{}.fade_distance, .min = 1e-4, .max = 0.5,
      .description = "the notch's holding torque fades to zero over this deflection"}};
  runtime::Parameter<double> stop_margin_{*this, {.name = "stop_margin", .unit = "rad",
      .default_value = VariableDoorStopParams{}.margin, .min = 0.0, .max = 0.3,
      .description = "the door stop ends this far before phi_obs"}};
  runtime::Parameter<double> stop_wall_stiffness_{*this, {.name = "stop_wall_stiffness",
      .unit = "N m/rad", .default_value = VariableDoorStopParams{}.wall_stiffness, .min = 1.0,
      .max = 1e6, .description = "stiff virtual wall at the stop position"}};
  runtime::Parameter<double> stop_wall_damping_{*this, {.name = "stop_wall_damping",
      .unit = "N m s/rad", .default_value = VariableDoorStopParams{}.wall_damping, .min = 1.0,
      .max = 1e5, .description = "damping of the wall; brakes a rebound off the stop"}};
  runtime::Parameter<double> stop_return_speed_{*this, {.name = "stop_return_speed",
      .unit = "rad/s", .default_value = VariableDoorStopParams{}.return_speed, .min = 1e-3,
      .max = 0.5, .description = "fastest the stop returns a door pushed through it "
                                 "(<= stop_retract_speed)"}};
  runtime::Parameter<double> stop_brake_dead_time_{*this, {.name = "stop_brake_dead_time",
      .unit = "s", .default_value = VariableDoorStopParams{}.brake_dead_time, .min = 0.0,
      .max = 0.5, .description = "dead time of the chain from the door's motion to the drive's "
                                 "full torque, for the full brake's stopping distance (a slower "
                                 "control cycle lengthens it)"}};
  runtime::Parameter<double> stop_retract_speed_{*this, {.name = "stop_retract_speed",
      .unit = "rad/s", .default_value = VariableDoorStopParams{}.retract_speed, .min = 1e-3,
      .max = 2.0, .description = "closing faster than this retracts a holding/released stop"}};
  runtime::Parameter<double> lock_speed_min_{*this, {.name = "lock_speed_min", .unit = "rad/s",
      .default_value = LockingSupportParams{}.speed_min, .min = 1e-3, .max = 5.0,
      .description = "lock's speed window at phi = 0, lower end (locking support 5.19)"}};
  runtime::Parameter<double> lock_speed_max_{*this, {.name = "lock_speed_max", .unit = "rad/s",
      .default_value = LockingSupportParams{}.speed_max, .min = 1e-3, .max = 5.0,
      .description = "lock's speed window at phi = 0, upper end"}};
  runtime::Parameter<double> lock_seal_energy_{*this, {.name = "lock_seal_energy", .unit = "J",
      .default_value = LockingSupportParams{}.seal_energy, .min = 0.0, .max = 50.0,
      .description = "energy the seal takes between contact and latch"}};
  runtime::Parameter<double> lock_zone_{*this, {.name = "lock_zone", .unit = "rad",
      .default_value = LockingSupportParams{}.zone, .min = 0.01, .max = 0.5,
      .description = "the locking support acts below this angle while closing"}};
  runtime::Parameter<double> lock_gain_{*this, {.name = "lock_gain", .unit = "N m s/rad",
      .default_value = LockingSupportParams{}.gain, .min = 0.0, .max = 1e4,
      .description = "velocity feedback gain of the locking support"}};
  runtime::Parameter<double> force_kp_{*this, {.name = "force_kp", .unit = "1",
      .default_value = ForceFeedbackParams{}.kp, .min = 0.0, .max = 10.0,
      .description = "proportional gain of the actuator force loop (5.21)"}};
  runtime::Parameter<double> force_kd_{*this, {.name = "force_kd", .unit = "s",
      .default_value = ForceFeedbackParams{}.kd, .min = 0.0, .max = 1.0,
      .description = "derivative gain of the actuator force loop (5.21)"}};
  runtime::Parameter<double> force_sensor_timeout_{*this, {.name = "force_sensor_timeout",
      .unit = "s", .default_value = 0.005, .min = 0.0005, .max = 1.0,
      .description = "an older actuator force reading is not fed back"}};
  runtime::Parameter<bool> collision_rendering_{*this, {.name = "collision_rendering",
      .default_value = true,
      .description = "haptic rendering of the avoidance zones: one-sided damping, repulsive "
                     "spring, stiff wall (thesis 4.1.5.2, repulsive force through the Jacobian)"}};
  runtime::Parameter<double> collision_damping_clearance_{*this, {
      .name = "collision_damping_clearance", .unit = "m",
      .default_value = CollisionRenderingParams{}.damping_clearance, .min = 0.002, .max = 1.0,
      .description = "gap below which motion towards the obstacle is damped (> spring)"}};
  runtime::Parameter<double> collision_spring_clearance_{*this, {
      .name = "collision_spring_clearance", .unit = "m",
      .default_value = CollisionRenderingParams{}.spring_clearance, .min = 0.002, .max = 1.0,
      .description = "gap below which the repulsive spring acts (> wall)"}};
  runtime::Parameter<double> collision_wall_clearance_{*this, {
      .name = "collision_wall_clearance", .unit = "m",
      .default_value = CollisionRenderingParams{}.wall_clearance, .min = 0.001, .max = 0.5,
      .description = "gap at which the stiff wall begins (perception.collision's "
                     "free_clearance: phi_obs)"}};
  runtime::Parameter<double> collision_zone_damping_{*this, {.name = "collision_zone_damping",
      .unit = "N s/m", .default_value = CollisionRenderingParams{}.zone_damping, .min = 0.0,
      .max = 1e4, .description = "one-sided damping of the approach at the nearest point"}};
  runtime::Parameter<double> collision_spring_stiffness_{*this, {
      .name = "collision_spring_stiffness", .unit = "N/m",
      .default_value = CollisionRenderingParams{}.spring_stiffness, .min = 0.0, .max = 1e5,
      .description = "repulsive spring per metre of depth into the spring zone"}};
  runtime::Parameter<double> collision_wall_stiffness_{*this, {
      .name = "collision_wall_stiffness", .unit = "N/m",
      .default_value = CollisionRenderingParams{}.wall_stiffness, .min = 100.0, .max = 1e6,
      .description = "stiff wall per metre into the wall (limited by torque_limit)"}};
  runtime::Parameter<double> collision_wall_damping_{*this, {.name = "collision_wall_damping",
      .unit = "N s/m", .default_value = CollisionRenderingParams{}.wall_damping, .min = 0.0,
      .max = 1e5, .description = "damping of the approach inside the wall"}};
  runtime::Parameter<double> collision_unknown_damping_{*this, {
      .name = "collision_unknown_damping", .unit = "N m s/rad",
      .default_value = CollisionRenderingParams{}.unknown_damping, .min = 0.0, .max = 1e4,
      .description = "damping of every motion while the surroundings are unknown"}};
  runtime::Parameter<double> collision_timeout_{*this, {.name = "collision_timeout",
      .unit = "s", .default_value = 0.1, .min = 0.002, .max = 1.0,
      .description = "a collision_state whose door estimate is older than this is stale "
                     "(perception.collision checks every 10 ms)"}};
  runtime::Parameter<double> max_gap_{*this, {.name = "max_gap", .unit = "s",
      .default_value = 0.02, .min = 0.002, .max = 1.0,
      .description = "a longer gap between estimates restarts the law's states"}};
  // clang-format on

  runtime::Input<msg::DoorEstimate> estimates_{
      *this, "door_estimate", "control", [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
  runtime::Input<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Input<msg::UserCommand> user_commands_{
      *this, "user_command", "command", [this](const msg::UserCommand& c) { OnUserCommand(c); }};
  runtime::Input<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control"};
  runtime::Output<msg::ActuatorCommand> command_{*this, "actuator_command", "control"};

  std::optional<ImpedanceController> controller_;
  UserProfile start_profile_;
  ControllerOutput last_;
  bool running_ = false;  // the law ran in the previous estimate's cycle
  std::uint64_t previous_stamp_ns_ = 0;
  msg::ActuatorCommand out_;
  // The last door angles by estimate stamp: the angle the collision check placed the door at.
  std::array<std::pair<std::uint64_t, double>, 256> angles_{};
  std::size_t next_angle_ = 0;
  Eigen::Vector3d last_normal_ = Eigen::Vector3d::Zero();  // kept through contact
};

}  // namespace activedoor::impedance_control
