#include "activedoor/motion_control/motion_control.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace activedoor::motion_control {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool SelectsMotionControl(msg::ControlLaw law) {
  return law == msg::LAW_MOTION_CONTROL || law == msg::LAW_EMERGENCY_BRAKE;
}

// The modes in which the door moves automatically: the monitored ones.
bool IsAutomaticMotion(msg::DoorModeState s) {
  return s == msg::MODE_AUTO_OPEN || s == msg::MODE_AUTO_CLOSE || s == msg::MODE_AUTO_PUSH_OPEN ||
         s == msg::MODE_AUTO_PUSH_CLOSE;
}

bool IsClosing(msg::DoorModeState s) {
  return s == msg::MODE_AUTO_CLOSE || s == msg::MODE_AUTO_PUSH_CLOSE;
}

bool DiffersBeyond(double a, double b, double tolerance) {
  if (std::isinf(a) || std::isinf(b)) return a != b;
  return std::abs(a - b) > tolerance;
}

std::string Format(const char* format, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace

MotionControl::MotionControl(runtime::ComponentContext context) : Component(std::move(context)) {}

runtime::Status MotionControl::OnConfigure() {
  if (closing_speed_ > max_velocity_) {
    return runtime::Error{
        Format("parameter closing_speed: %.3f rad/s exceeds max_velocity = "
               "%.3f rad/s, the approach could never reach it",
               closing_speed_, max_velocity_)};
  }
  if (max_opening_ <= latch_angle_) {
    return runtime::Error{
        Format("parameter max_opening: %.3f rad must lie above latch_angle = "
               "%.3f rad",
               max_opening_, latch_angle_)};
  }
  const TrajectoryLimits auto_limits{.max_velocity = max_velocity_,
                                     .max_acceleration = max_acceleration_};
  const TrajectoryLimits push_limits{.max_velocity = push_speed_,
                                     .max_acceleration = max_acceleration_};
  const TrajectoryLimits stop_limits{.max_velocity = max_velocity_,
                                     .max_acceleration = stop_deceleration_};
  const MotionControllerParams control{.kp = kp_,
                                       .torque_limit = torque_limit_,
                                       .friction_compensation = friction_compensation_,
                                       .friction_speed_band = friction_speed_band_};
  const EmergencyStopParams emergency{.torque_limit = torque_limit_,
                                      .standstill_speed = standstill_speed_};
  const TrackingErrorMonitorParams monitor{.threshold = tracking_threshold_,
                                           .duration = tracking_time_ms_ * 1e-3};
  for (const std::string& error :
       {ValidateLimits(auto_limits), ValidateLimits(push_limits), ValidateLimits(stop_limits),
        ValidateParams(control), ValidateParams(emergency), ValidateParams(monitor)}) {
    if (!error.empty()) return runtime::Error{"parameter " + error};
  }
  auto_planner_ = TrajectoryPlanner(auto_limits);
  push_planner_ = TrajectoryPlanner(push_limits);
  stop_planner_ = TrajectoryPlanner(stop_limits);
  controller_ = MotionController(model_, control);
  emergency_ = EmergencyStop(emergency);
  monitor_ = TrackingErrorMonitor(monitor);
  bound_rate_.Reset();
  EndSession();
  return {};
}

runtime::Status MotionControl::OnDeactivate() {
  EndSession();
  return {};
}

void MotionControl::EndSession() {
  in_session_ = false;
  session_mode_ = msg::MODE_READY;
  have_reference_ = false;
  bound_warned_ = false;
  latched_ = false;
  seal_reached_ = false;
  tripped_ = false;
  emergency_.Reset();
  monitor_.Reset();
}

void MotionControl::OnMode(const msg::DoorMode& mode) {
  if (SelectsMotionControl(mode.active_law())) return;
  // The state machine has taken the door away (safe state: drive off and braked by the hal):
  // the trip has done its job. Clearing it lets the state machine reset; keeping it would
  // hold the door in the safe state for good.
  EndSession();
  ClearFault(kFaultTrackingError);
}

void MotionControl::OnEstimate(const msg::DoorEstimate& estimate) {
  // Also while another law runs: an opening behind a walking person then knows its pace at once.
  bound_rate_.Update(static_cast<double>(estimate.header().stamp_ns()) * 1e-9, Bound());
  const msg::DoorMode* mode = door_mode_.latest();
  if (mode == nullptr || !SelectsMotionControl(mode->active_law())) {
    EndSession();
    return;  // another law (or none) drives the door: publish nothing
  }
  command_.source(msg::COMMAND_SOURCE_MOTION_CONTROL);
  command_.torque_limit({torque_limit_.value()});
  command_.input_stamp_ns(estimate.header().stamp_ns());
  const double now = static_cast<double>(estimate.header().stamp_ns()) * 1e-9;
  if (!estimate.valid() || estimate.position().empty() || estimate.velocity().empty()) {
    // No state to control with: hold the door as the safe state would, and plan from the
    // door again once it is known.
    have_reference_ = false;
    SetActuatorMode(msg::ACTUATOR_MODE_BRAKE);
  } else {
    const DoorFeedback door{
        .position = estimate.position()[0],
        .velocity = estimate.velocity()[0],
        .inclination = {.pitch = estimate.inclination()[0], .roll = estimate.inclination()[1]}};
    Cycle(*mode, door, now);
  }
  const runtime::Status sent = command_out_.Publish(command_);
  if (!sent) logger().WarnThrottled(Now(), std::chrono::seconds(1), sent.message());
}

void MotionControl::Cycle(const msg::DoorMode& mode, const DoorFeedback& door, double now) {
  const msg::DoorModeState state = mode.state();
  if (!in_session_ || state != session_mode_) EnterMode(state, door, now);
  if (tripped_) {
    SetActuatorMode(msg::ACTUATOR_MODE_DISABLED);
    return;
  }
  if (mode.active_law() == msg::LAW_EMERGENCY_BRAKE || state == msg::MODE_EMERGENCY_STOP) {
    const EmergencyCommand stop = emergency_.Update(door.velocity);
    if (stop.brake) {
      SetActuatorMode(msg::ACTUATOR_MODE_BRAKE);
    } else {
      SetTorque(stop.torque);
    }
    return;
  }
  if (!IsAutomaticMotion(state)) {  // PUSH_STOP, REGULAR_STOP: the stop planned on entry
    Track(door, now, /*monitored=*/false);
    return;
  }
  const std::optional<PlanKey> key = MotionGoal(mode);
  // A bound being followed is replanned on every new value: the plan cruises for one refresh
  // only, a skipped update would brake it.
  const bool following = bound_rate_.rate() > 0.0 && key->bound != plan_key_.bound;
  if (!have_reference_ || key->mode != plan_key_.mode || following ||
      DiffersBeyond(key->goal, plan_key_.goal, replan_tolerance_) ||
      DiffersBeyond(key->bound, plan_key_.bound, replan_tolerance_)) {
    PlanMotion(*key, door, now);
  }
  const bool to_latch = IsClosing(state) && plan_key_.goal <= latch_angle_;
  if (to_latch && door.position <= latch_angle_ + seal_zone_) seal_reached_ = true;
  if (latched_ || (to_latch && door.position <= latch_angle_)) {
    // The closing approach brought the door into the lock: leave it to the lock.
    latched_ = true;
    reference_ = trajectory_.Sample(now);
    SetActuatorMode(msg::ACTUATOR_MODE_DISABLED);
    return;
  }
  Track(door, now, /*monitored=*/!seal_reached_);
}

void MotionControl::EnterMode(msg::DoorModeState state, const DoorFeedback& door, double now) {
  in_session_ = true;
  session_mode_ = state;
  latched_ = false;
  seal_reached_ = false;
  bound_warned_ = false;
  monitor_.Reset();
  emergency_.Reset();
  switch (state) {
    case msg::MODE_AUTO_OPEN:
    case msg::MODE_AUTO_CLOSE:
    case msg::MODE_AUTO_PUSH_OPEN:
    case msg::MODE_AUTO_PUSH_CLOSE:
      break;  // planned in Cycle, from the running reference if there is one
    case msg::MODE_EMERGENCY_STOP:
      have_reference_ = false;
      break;
    default:
      // A stop from where the door really is: after a touch the user may hold it, and the
      // reference must not pull it back to where the old motion would have been.
      trajectory_ = stop_planner_.PlanStop({door.position, door.velocity}, now);
      have_reference_ = true;
      plan_key_ = {.mode = state};
      break;
  }
}

std::optional<MotionControl::PlanKey> MotionControl::MotionGoal(const msg::DoorMode& mode) const {
  const msg::DoorModeState state = mode.state();
  if (!IsAutomaticMotion(state)) return std::nullopt;
  const bool has_target =
      !mode.target_position().empty() && std::isfinite(mode.target_position()[0]);
  double goal = IsClosing(state) ? latch_angle_.value() : max_opening_.value();
  if (has_target && (state == msg::MODE_AUTO_OPEN || state == msg::MODE_AUTO_CLOSE)) {
    goal = std::clamp(mode.target_position()[0], latch_angle_.value(), max_opening_.value());
  }
  return PlanKey{.mode = state, .goal = goal, .bound = Bound()};
}

double MotionControl::Bound() const {
  const msg::CollisionState* collision = collision_.latest();
  if (collision == nullptr || collision->max_collision_free_position().empty()) return kInfinity;
  const double phi_obs = collision->max_collision_free_position()[0];
  return std::isfinite(phi_obs) ? phi_obs - obstacle_margin_ : kInfinity;
}

void MotionControl::PlanMotion(const PlanKey& key, const DoorFeedback& door, double now) {
  MotionState from{door.position, door.velocity};
  double from_acceleration = 0.0;
  if (have_reference_) {
    const ReferenceState running = trajectory_.Sample(now);
    from = {running.position, running.velocity};
    from_acceleration = running.acceleration;
  }
  const bool push = key.mode == msg::MODE_AUTO_PUSH_OPEN || key.mode == msg::MODE_AUTO_PUSH_CLOSE;
  // The next value of a moving bound may come a collision cycle late (100 or 110 ms in the
  // simulator): half an interval more than the mean keeps the follow zone from running out.
  const PlanRequest request{
      .from = from,
      .start_time = now,
      .goal_position = key.goal,
      .upper_bound = key.bound,
      .bound_rate = bound_rate_.rate(),
      .bound_refresh = 1.5 * bound_rate_.refresh_interval(),
      .from_acceleration = from_acceleration,
      .forward_only = key.mode == msg::MODE_AUTO_OPEN || key.mode == msg::MODE_AUTO_PUSH_OPEN};
  const bool to_latch = IsClosing(key.mode) && key.goal <= latch_angle_;
  const auto plan_with = [&](const TrajectoryPlanner& planner) {
    return to_latch ? planner.PlanLatchApproach(request, closing_speed_) : planner.Plan(request);
  };
  PlanResult plan = plan_with(push ? push_planner_ : auto_planner_);
  if (!plan.bound_honoured) {
    // phi_obs came closer than the comfortable braking distance: brake as hard as a stop may.
    const TrajectoryPlanner braking(
        {.max_velocity = push ? push_speed_ : max_velocity_,
         .max_acceleration = std::max<double>(stop_deceleration_, max_acceleration_)});
    plan = to_latch ? plan_with(braking) : braking.PlanBrake(request);
  }
  trajectory_ = plan.trajectory;
  have_reference_ = true;
  plan_key_ = key;
  if (plan.bound_honoured) {
    bound_warned_ = false;
  } else if (!bound_warned_) {
    bound_warned_ = true;
    logger().Warn(
        Format("phi_obs - margin = %.3f rad lies within the braking distance: the "
               "reference brakes at stop_deceleration and passes it by %.3f rad",
               key.bound, plan.bound_overshoot));
  }
}

void MotionControl::Track(const DoorFeedback& door, double now, bool monitored) {
  reference_ = trajectory_.Sample(now);
  const ControlTorque out = controller_.Compute(reference_, door);
  if (monitored && monitor_.Update(out.position_error, now)) {
    tripped_ = true;
    const std::string message = Format("tracking error %.3f rad for %.0f ms", monitor_.peak_error(),
                                       monitor_.excursion_duration() * 1e3) +
                                Format(" (limit %.3f rad for %.0f ms): actuator disabled",
                                       tracking_threshold_, tracking_time_ms_);
    ReportFault(kFaultTrackingError, message);  // the runtime logs it
    SetActuatorMode(msg::ACTUATOR_MODE_DISABLED);
    return;
  }
  SetTorque(out.torque);
}

void MotionControl::SetTorque(double torque) {
  command_.mode(msg::ACTUATOR_MODE_TORQUE);
  command_.torque({torque});
}

void MotionControl::SetActuatorMode(msg::ActuatorControlMode mode) {
  command_.mode(mode);
  command_.torque({0.0});
}

}  // namespace activedoor::motion_control
