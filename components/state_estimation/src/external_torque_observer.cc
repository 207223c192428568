#include "activedoor/state_estimation/external_torque_observer.h"

#include <algorithm>
#include <cmath>

namespace activedoor::state_estimation {

std::string CheckParams(const ExternalTorqueObserverParams& p) {
  const auto bad = [](const char* name, double v, const char* rule) {
    return std::string("ExternalTorqueObserverParams.") + name + " = " + std::to_string(v) + ": " +
           rule;
  };
  if (!std::isfinite(p.time_constant) || p.time_constant < 0.0) {
    return bad("time_constant", p.time_constant, "must be >= 0 (0: no smoothing)");
  }
  if (!std::isfinite(p.moving_speed) || p.moving_speed <= 0.0) {
    return bad("moving_speed", p.moving_speed, "must be > 0");
  }
  if (!std::isfinite(p.hinge_friction) || p.hinge_friction < 0.0) {
    return bad("hinge_friction", p.hinge_friction, "must be >= 0");
  }
  return {};
}

ExternalTorqueObserver::ExternalTorqueObserver(const ExternalTorqueObserverParams& params,
                                               const door_model::SwingDoorModel& model)
    : params_(params), model_(model) {}

ExternalTorqueEstimate ExternalTorqueObserver::Raw(const Eigen::Vector3d& x,
                                                   const Eigen::Matrix3d& P,
                                                   const door_model::Inclination& inclination,
                                                   double applied_torque) const {
  const double phi = x(0);
  const double speed = std::abs(x(1));
  // 0 at standstill, 1 once clearly moving: the share of the friction term that is known.
  const double moving = std::clamp((speed - params_.moving_speed) / params_.moving_speed, 0.0, 1.0);
  const double friction = moving * params_.hinge_friction * (x(1) > 0.0 ? 1.0 : -1.0);
  ExternalTorqueEstimate e;
  e.torque =
      model_.inertia() * x(2) - model_.GravityTorque(phi, inclination) - applied_torque + friction;
  const Eigen::RowVector3d g(-model_.GravityTorqueSlope(phi, inclination), 0.0, model_.inertia());
  const double unknown_friction = (1.0 - moving) * params_.hinge_friction;
  e.variance = (g * P * g.transpose())(0, 0) + unknown_friction * unknown_friction / 3.0;
  return e;
}

const ExternalTorqueEstimate& ExternalTorqueObserver::Update(
    std::int64_t stamp_ns, const Eigen::Vector3d& state, const Eigen::Matrix3d& covariance,
    const door_model::Inclination& inclination, double applied_torque) {
  const ExternalTorqueEstimate raw = Raw(state, covariance, inclination, applied_torque);
  if (!primed_ || params_.time_constant <= 0.0) {
    estimate_ = raw;
    last_stamp_ns_ = stamp_ns;
  } else if (stamp_ns > last_stamp_ns_) {  // a repeated stamp leaves the estimate as it is
    const double dt = static_cast<double>(stamp_ns - last_stamp_ns_) * 1e-9;
    const double alpha = 1.0 - std::exp(-dt / params_.time_constant);
    estimate_.torque += alpha * (raw.torque - estimate_.torque);
    estimate_.variance += alpha * (raw.variance - estimate_.variance);
    last_stamp_ns_ = stamp_ns;
  }
  primed_ = true;
  return estimate_;
}

}  // namespace activedoor::state_estimation
