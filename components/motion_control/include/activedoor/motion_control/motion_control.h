// door.motion_control: the automatic door motion (thesis 5.2.3, Fig. 5.18). Consumes the
// door estimate, the door mode the state machine decides and the collision-free bound phi_obs;
// produces one actuator command per estimate, but only while door_mode.active_law selects it
// (LAW_MOTION_CONTROL or LAW_EMERGENCY_BRAKE). The command carries the estimate's stamp.
//
//   AUTO_OPEN / AUTO_CLOSE        trajectory to door_mode.target_position[0] (empty: max_opening
//                                 / the latch) at max_velocity, max_acceleration; the goal never
//                                 beyond phi_obs - obstacle_margin; replanned from the running
//                                 reference (continuous) when the goal or phi_obs changes; a
//                                 phi_obs inside the braking distance brakes at once, at most
//                                 at stop_deceleration (PlanBrake; warns if even that is too
//                                 late). A phi_obs that moves on (a moving obstacle, rate from
//                                 BoundRateEstimator) is followed without stopping on each of
//                                 its values (PlanFollow, replanned on each change); one that
//                                 comes closer is anticipated (PlanAhead).
//   AUTO_PUSH_OPEN / _CLOSE       the same toward max_opening / the latch at push_speed.
//   closing to the latch          the approach arrives with closing_speed (the push modes speed
//                                 up to it just before the latch); once the estimate is at or
//                                 below latch_angle the lock has it: DISABLED (no torque).
//   PUSH_STOP / REGULAR_STOP      stop trajectory from the estimated state at stop_deceleration,
//                                 then hold there.
//   EMERGENCY_STOP                bang-bang: -sign(phidot) torque_limit, then BRAKE at rest.
// The torque is tau = J (phiddot_r + Kp e + Kd e') - tau_G + friction (5.11, 5.12).
// An invalid estimate (or one without position/velocity) gets BRAKE, as in the safe state.
//
// Fault 1 (tracking error): |phi_r - phi| above tracking_error_threshold for longer than
// tracking_error_time during AUTO_OPEN/CLOSE/PUSH_OPEN/PUSH_CLOSE (not once a closing door has
// reached the seal zone: the seal, unmodelled by design, may bounce it back while the
// reference goes on to the latch; a hand in the gap is the clamping sensor's job, and the
// torque there is limited as everywhere). From then on the commands are DISABLED until the
// active law leaves motion control (the state machine's safe state); then the fault is
// cleared, so the state machine can reset, and a new automatic mode starts afresh.
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/door_model/swing_door_model.h"
#include "activedoor/motion_control/bound_rate_estimator.h"
#include "activedoor/motion_control/emergency_stop.h"
#include "activedoor/motion_control/motion_controller.h"
#include "activedoor/motion_control/tracking_error_monitor.h"
#include "activedoor/motion_control/trajectory_planner.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::motion_control {

class MotionControl final : public runtime::Component {
 public:
  explicit MotionControl(runtime::ComponentContext context);

  static constexpr std::uint32_t kFaultTrackingError = 1;

  // For tests: the reference of the last cycle and whether the monitor has tripped.
  const ReferenceState& reference() const { return reference_; }
  bool tracking_tripped() const { return tripped_; }
  // False while the running plan passes phi_obs - margin (it came within even the braking
  // distance of stop_deceleration); a warning is logged once per such plan.
  bool bound_honoured() const { return !bound_warned_; }

 private:
  // What the current plan was made for; a change beyond replan_tolerance replans.
  struct PlanKey {
    msg::DoorModeState mode = msg::MODE_READY;
    double goal = 0.0;
    double bound = 0.0;
  };

  runtime::Status OnConfigure() override;
  runtime::Status OnDeactivate() override;
  void OnEstimate(const msg::DoorEstimate& estimate);
  void OnMode(const msg::DoorMode& mode);
  void EndSession();
  // The command of one cycle; fills command_.
  void Cycle(const msg::DoorMode& mode, const DoorFeedback& door, double now);
  void EnterMode(msg::DoorModeState state, const DoorFeedback& door, double now);
  // Plans the motion of an automatic mode toward `key`, from the running reference if there
  // is one, else from the door.
  void PlanMotion(const PlanKey& key, const DoorFeedback& door, double now);
  std::optional<PlanKey> MotionGoal(const msg::DoorMode& mode) const;
  void Track(const DoorFeedback& door, double now, bool monitored);
  void SetTorque(double torque);
  void SetActuatorMode(msg::ActuatorControlMode mode);  // with zero torque
  double Bound() const;

  runtime::Parameter<double> max_velocity_{
      *this,
      {.name = "max_velocity",
       .unit = "rad/s",
       .default_value = 0.6,
       .min = 0.01,
       .max = 2.0,
       .description = "speed limit of the automatic opening and closing"}};
  runtime::Parameter<double> max_acceleration_{
      *this,
      {.name = "max_acceleration",
       .unit = "rad/s^2",
       .default_value = 1.0,
       .min = 0.05,
       .max = 5.0,
       .description = "acceleration limit of every planned motion and stop"}};
  // 3 rad/s^2 = 43 N m of the 50 N m torque limit on the nominal door (the planner's
  // "maximum acceleration of the actuator", 5.2.3.2), 7 N m left for detent and gravity. At
  // 1 rad/s^2 a door at 0.6 rad/s would run on for 0.18 rad (20 cm at the handle) after a
  // touch or a clamping warning.
  runtime::Parameter<double> stop_deceleration_{
      *this,
      {.name = "stop_deceleration",
       .unit = "rad/s^2",
       .default_value = 3.0,
       .min = 0.05,
       .max = 10.0,
       .description = "deceleration of PUSH_STOP and REGULAR_STOP, and of the braking when "
                      "phi_obs comes within the braking distance of max_acceleration"}};
  runtime::Parameter<double> push_speed_{
      *this,
      {.name = "push_speed",
       .unit = "rad/s",
       .default_value = 0.3,
       .min = 0.01,
       .max = 1.0,
       .description = "speed of the slow motion while APO/APC is held"}};
  // 0.5 rad/s: the door has to compress the seal (1.5 J in sim/params/swing_door_bmw3_like)
  // with at most torque_limit; it then reaches the lock at ~0.24 rad/s, inside the lock's
  // window of 0.1-0.6 rad/s. Below ~0.45 rad/s it bounces off the seal.
  runtime::Parameter<double> closing_speed_{
      *this,
      {.name = "closing_speed",
       .unit = "rad/s",
       .default_value = 0.5,
       .min = 0.01,
       .max = 1.0,
       .description = "reference speed at the latch angle at the end of a closing approach"}};
  runtime::Parameter<double> seal_zone_{
      *this,
      {.name = "seal_zone",
       .unit = "rad",
       .default_value = 0.03,
       .min = 0.0,
       .max = 0.2,
       .description = "above the latch: once a closing door is this close, the seal and the "
                      "lock take over and the tracking monitor stops"}};
  runtime::Parameter<double> latch_angle_{
      *this,
      {.name = "latch_angle",
       .unit = "rad",
       .default_value = 0.0,
       .min = -0.1,
       .max = 0.3,
       .description = "door angle at which the lock catches the closing door"}};
  runtime::Parameter<double> max_opening_{
      *this,
      {.name = "max_opening",
       .unit = "rad",
       .default_value = 1.2,
       .min = 0.1,
       .max = 2.0,
       .description = "fully open: goal of AUTO_OPEN without a target and of AUTO_PUSH_OPEN"}};
  // 5 mrad (5.5 mm at the outer handle): twice the largest overshoot of the door past its
  // reference in the tests against the simulated door (2.7 mrad).
  runtime::Parameter<double> obstacle_margin_{
      *this,
      {.name = "obstacle_margin",
       .unit = "rad",
       .default_value = 0.005,
       .min = 0.0,
       .max = 0.3,
       .description = "the goal stays this far below phi_obs"}};
  runtime::Parameter<double> replan_tolerance_{
      *this,
      {.name = "replan_tolerance",
       .unit = "rad",
       .default_value = 0.002,
       .min = 0.0,
       .max = 0.1,
       .description = "changes of goal or phi_obs up to this do not replan"}};
  runtime::Parameter<double> kp_{
      *this,
      {.name = "kp",
       .unit = "1/s^2",
       .default_value = 225.0,
       .min = 1.0,
       .max = 10000.0,
       .description = "position gain of (5.11); Kd = 2 sqrt(Kp) (critical damping)"}};
  runtime::Parameter<double> torque_limit_{
      *this,
      {.name = "torque_limit",
       .unit = "Nm",
       .default_value = 50.0,
       .min = 1.0,
       .max = 150.0,
       .description = "saturation of the commanded torque, also the emergency stop's torque"}};
  runtime::Parameter<double> friction_compensation_{
      *this,
      {.name = "friction_compensation",
       .default_value = 1.0,
       .min = 0.0,
       .max = 2.0,
       .description = "share of the model's hinge friction compensated along the reference"}};
  runtime::Parameter<double> friction_speed_band_{
      *this,
      {.name = "friction_speed_band",
       .unit = "rad/s",
       .default_value = 0.02,
       .min = 1e-4,
       .max = 1.0,
       .description = "reference speed at which the friction compensation is complete"}};
  runtime::Parameter<double> tracking_threshold_{
      *this,
      {.name = "tracking_error_threshold",
       .unit = "rad",
       .default_value = 0.05,
       .min = 0.001,
       .max = 1.0,
       .description = "tracking error that, held for tracking_error_time, disables the drive"}};
  runtime::Parameter<double> tracking_time_ms_{
      *this,
      {.name = "tracking_error_time",
       .unit = "ms",
       .default_value = 100.0,
       .min = 0.0,
       .max = 10000.0,
       .description = "how long the tracking error may stay above its threshold"}};
  runtime::Parameter<double> standstill_speed_{
      *this,
      {.name = "standstill_speed",
       .unit = "rad/s",
       .default_value = 0.02,
       .min = 0.001,
       .max = 0.5,
       .description = "below this speed the emergency stop engages the brake"}};

  runtime::Input<msg::DoorEstimate> estimate_{
      *this, "door_estimate", "control", [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
  runtime::Input<msg::DoorMode> door_mode_{*this, "door_mode", "state",
                                           [this](const msg::DoorMode& m) { OnMode(m); }};
  runtime::Input<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Output<msg::ActuatorCommand> command_out_{*this, "actuator_command", "control"};

  door_model::SwingDoorModel model_;
  TrajectoryPlanner auto_planner_;
  TrajectoryPlanner push_planner_;
  TrajectoryPlanner stop_planner_;
  MotionController controller_{model_};
  EmergencyStop emergency_;
  TrackingErrorMonitor monitor_;
  BoundRateEstimator bound_rate_;  // of phi_obs, fed every estimate whichever law runs

  // The session: from the first cycle the law selects this component until it no longer does.
  bool in_session_ = false;
  msg::DoorModeState session_mode_ = msg::MODE_READY;
  bool have_reference_ = false;
  Trajectory trajectory_;
  PlanKey plan_key_;
  bool bound_warned_ = false;
  bool latched_ = false;
  bool seal_reached_ = false;  // a closing approach brought the door into the seal zone
  bool tripped_ = false;
  ReferenceState reference_;
  msg::ActuatorCommand command_;
};

}  // namespace activedoor::motion_control
