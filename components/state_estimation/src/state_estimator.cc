#include "activedoor/state_estimation/state_estimator.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace activedoor::state_estimation {
namespace {

bool Has(const msg::SensorFrame& frame, msg::SensorSignal signal) {
  return (frame.valid_mask() & (1u << static_cast<unsigned>(signal))) != 0;
}

}  // namespace

StateEstimator::StateEstimator(runtime::ComponentContext context) : Component(std::move(context)) {
  frames_.set_on_deadline_missed([this] { OnSensorSilent("sensor frames missed their deadline"); });
  frames_.set_on_writer_lost([this] { OnSensorSilent("the sensor frame writer was lost"); });
}

runtime::Status StateEstimator::OnConfigure() {
  door_model::SwingDoorModelParams model_params;
  model_params.accelerometer_lever = accelerometer_lever_;
  model_params.hinge_friction = hinge_friction_;
  const door_model::SwingDoorModel model(model_params);

  encoder_step_ =
      2.0 * std::numbers::pi / (static_cast<double>(encoder_counts_per_rev_.value()) * gear_ratio_);
  DoorEkfParams ekf{.jerk_spectral_density = jerk_spectral_density_,
                    .potentiometer_variance = potentiometer_variance_,
                    .potentiometer_resolution = potentiometer_resolution_,
                    .encoder_resolution = encoder_step_,
                    .accelerometer_variance = accelerometer_variance_,
                    .accelerometer_resolution = accelerometer_resolution_,
                    .accelerometer_bandwidth = accelerometer_bandwidth_,
                    .accelerometer_range = accelerometer_range_,
                    .accelerometer_bias_drift = accelerometer_bias_drift_,
                    .max_gap = max_gap_,
                    .encoder_referenced_to_potentiometer = encoder_referenced_};
  if (std::string why = CheckParams(ekf); !why.empty()) return runtime::Error{name() + ": " + why};
  const ExternalTorqueObserverParams observer{.time_constant = observer_time_constant_,
                                              .moving_speed = observer_moving_speed_,
                                              .hinge_friction = hinge_friction_};
  if (std::string why = CheckParams(observer); !why.empty()) {
    return runtime::Error{name() + ": " + why};
  }
  // The accelerometer's own low-pass settles to < 1 % in 5 time constants of standing still.
  const double bandwidth = accelerometer_bandwidth_;
  const StartupInclinationParams startup{
      .settle = bandwidth > 0.0 ? 5.0 / (2.0 * std::numbers::pi * bandwidth) : 0.0,
      .window = startup_gravity_window_,
      .rest_speed = startup_rest_speed_};
  if (std::string why = CheckParams(startup); !why.empty()) {
    return runtime::Error{name() + ": " + why};
  }
  ekf_.emplace(ekf, model);
  inclination_.emplace(inclination_time_constant_);
  startup_inclination_.emplace(startup, model);
  observer_.emplace(observer, model);
  out_.covariance(std::vector<double>(9, 0.0));
  return {};
}

runtime::Status StateEstimator::OnActivate() {
  ekf_->Reset();
  observer_->Reset();
  inclination_->Reset();
  startup_inclination_->Reset();
  potentiometer_lost_since_ns_.reset();
  potentiometer_fault_ = false;
  silent_ = false;
  return {};
}

DoorMeasurement StateEstimator::Measure(const msg::SensorFrame& frame, std::int64_t stamp_ns) {
  DoorMeasurement z;
  if (Has(frame, msg::SENSOR_POTENTIOMETER) && !frame.joint_angle().empty()) {
    z.potentiometer = frame.joint_angle()[0];
  }
  if (Has(frame, msg::SENSOR_ENCODER)) {
    if (!frame.encoder_angle().empty()) {
      z.encoder = frame.encoder_angle()[0];
    } else if (!frame.encoder_count().empty()) {
      z.encoder = (static_cast<double>(frame.encoder_count()[0]) + 0.5) * encoder_step_;
    }
  }
  if (Has(frame, msg::SENSOR_ACCELEROMETER) && !frame.acceleration().empty()) {
    z.accelerometer = frame.acceleration()[0];  // dropped below while the inclination is unknown
  }
  if (Has(frame, msg::SENSOR_INCLINATION)) {
    inclination_->Update(stamp_ns,
                         {.pitch = frame.inclination()[0], .roll = frame.inclination()[1]});
  }
  z.inclination = Inclination();
  if (!GravityKnown()) z.accelerometer.reset();
  return z;
}

bool StateEstimator::GravityKnown() const {
  return inclination_->has_value() || startup_inclination_->has_value();
}

door_model::Inclination StateEstimator::Inclination() const {
  return inclination_->has_value() ? inclination_->value() : startup_inclination_->value();
}

void StateEstimator::WatchPotentiometer(bool valid, std::int64_t stamp_ns) {
  if (valid) {
    potentiometer_lost_since_ns_.reset();
    if (potentiometer_fault_) {
      potentiometer_fault_ = false;
      ClearFault(kFaultPotentiometerLost);
    }
    return;
  }
  if (!potentiometer_lost_since_ns_) potentiometer_lost_since_ns_ = stamp_ns;
  const double lost_for = static_cast<double>(stamp_ns - *potentiometer_lost_since_ns_) * 1e-9;
  if (!potentiometer_fault_ && lost_for >= potentiometer_timeout_ - 1e-12) {
    potentiometer_fault_ = true;
    char why[160];
    std::snprintf(why, sizeof why,
                  "hinge potentiometer invalid for %.1f ms (potentiometer_timeout %.1f ms); "
                  "estimate marked invalid",
                  lost_for * 1e3, potentiometer_timeout_.value() * 1e3);
    ReportFault(kFaultPotentiometerLost, why);
  }
}

void StateEstimator::OnFrame(const msg::SensorFrame& frame) {
  const auto stamp_ns = static_cast<std::int64_t>(frame.header().stamp_ns());
  if (silent_) {
    silent_ = false;
    ClearFault(kFaultSensorSilent);
  }
  const DoorMeasurement z = Measure(frame, stamp_ns);
  const bool potentiometer_ok = z.potentiometer && std::isfinite(*z.potentiometer);
  WatchPotentiometer(potentiometer_ok, stamp_ns);

  if (ekf_->Step(stamp_ns, z) == StepOutcome::kRejectedStamp) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1),
                           "sensor frame stamp did not advance; frame ignored");
  }
  const bool converged =
      ekf_->initialised() && std::sqrt(ekf_->covariance()(1, 1)) < valid_velocity_stddev_.value();
  if (!inclination_->has_value()) {
    // Until the fit exists Measure() keeps the accelerometer from the filter; it comes here.
    const bool accelerometer =
        Has(frame, msg::SENSOR_ACCELEROMETER) && !frame.acceleration().empty();
    startup_inclination_->Update(
        stamp_ns, ekf_->angle(), converged ? std::optional<double>(ekf_->velocity()) : std::nullopt,
        accelerometer ? std::optional<double>(frame.acceleration()[0]) : std::nullopt);
  }
  if (ekf_->initialised() && GravityKnown()) {
    // No status, or a stale one: the hal is gone and the drive has switched its torque off.
    const msg::ActuatorStatus* status = actuator_status_.latest();
    const bool fresh = status && !status->applied_torque().empty() &&
                       runtime::ToSeconds(Now() - actuator_status_.received_at()) <=
                           actuator_status_timeout_.value();
    const double applied = fresh ? status->applied_torque()[0] : 0.0;
    observer_->Update(stamp_ns, ekf_->state(), ekf_->covariance(), Inclination(), applied);
  } else {
    observer_->Reset();  // its first estimate comes with the first gravity model known
  }
  Publish(converged && GravityKnown() && !potentiometer_fault_);
}

void StateEstimator::Publish(bool valid) {
  const DoorEkf& f = *ekf_;
  out_.position({f.angle()});
  out_.velocity({f.velocity()});
  out_.acceleration({f.acceleration()});
  const Eigen::Matrix3d p = f.covariance();
  std::vector<double>& covariance = out_.covariance();  // sized 3 x 3 on configure
  for (Eigen::Index r = 0; r < 3; ++r) {
    for (Eigen::Index c = 0; c < 3; ++c) covariance[static_cast<std::size_t>(3 * r + c)] = p(r, c);
  }
  out_.external_torque({observer_->estimate().torque});
  out_.external_torque_variance({observer_->estimate().variance});
  const door_model::Inclination inclination = Inclination();
  out_.inclination({inclination.pitch, inclination.roll});
  out_.valid(valid);
  if (auto s = estimate_.Publish(out_); !s) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1), s.message());
  }
}

void StateEstimator::OnSensorSilent(const char* why) {
  // The deadline fires once per period while the frames stay away: report once, but keep
  // publishing the invalid estimate so that its readers see it is not stale.
  if (!silent_) {
    ReportFault(kFaultSensorSilent, std::string(why) + "; filter reset, estimate invalid");
  }
  silent_ = true;
  ekf_->Reset();
  observer_->Reset();
  Publish(false);
}

}  // namespace activedoor::state_estimation
