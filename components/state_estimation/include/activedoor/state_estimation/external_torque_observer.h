// Observer of the external (user or obstacle) torque on a 1-DOF swing door from the inverse
// nominal door model (thesis 5.2.2, Eq. (5.8)):
//   J phi_ddot = tau_G(phi, incl) + tau_A + tau_ext - tau_F sign(phi_dot)
//   =>  tau_ext = J phi_ddot - tau_G(phi, incl) - tau_A + tau_F sign(phi_dot)
// with the EKF's phi, phi_dot, phi_ddot and the torque tau_A the drive actually applied. While
// the door stands (|phi_dot| < moving_speed) the dry friction can hold anything up to its
// static level in either direction, so its term is left out and its uncertainty added to the
// variance instead; between moving_speed and twice that the term ramps in, so the estimate does
// not jump when the door starts. The raw estimate is smoothed by a first-order low-pass of
// time constant `time_constant`, and so is its variance
//   var = g P g^T (+ tau_F^2 / 3 at standstill),  g = d tau_ext / d x = [-tau_G'(phi), 0, J],
// (smoothing the variance like the value is right for the EKF's errors, which are correlated
// over many samples, and errs on the safe side otherwise).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "activedoor/door_model/swing_door_model.h"

namespace activedoor::state_estimation {

struct ExternalTorqueObserverParams {
  double time_constant = 0.01;  // [s] low-pass on the estimate; 0 = none
  double moving_speed = 0.02;   // [rad/s] below: standing, friction direction unknown
  double hinge_friction = 4.0;  // [N m] dynamic Coulomb friction tau_F (4.2.1.10)
};

// Empty when usable, else which parameter is wrong and why.
std::string CheckParams(const ExternalTorqueObserverParams& params);

struct ExternalTorqueEstimate {
  double torque = 0.0;    // [N m] tau_ext, opening positive
  double variance = 0.0;  // [N^2 m^2]
};

class ExternalTorqueObserver {
 public:
  ExternalTorqueObserver(const ExternalTorqueObserverParams& params,
                         const door_model::SwingDoorModel& model);

  // One step at `stamp_ns` with the EKF's state and covariance, the inclination it used and the
  // applied actuator torque [N m]. The first step after Reset() takes the raw value.
  const ExternalTorqueEstimate& Update(std::int64_t stamp_ns, const Eigen::Vector3d& state,
                                       const Eigen::Matrix3d& covariance,
                                       const door_model::Inclination& inclination,
                                       double applied_torque);
  void Reset() { primed_ = false; }

  // The unsmoothed tau_ext and its variance for one state (no memory).
  ExternalTorqueEstimate Raw(const Eigen::Vector3d& state, const Eigen::Matrix3d& covariance,
                             const door_model::Inclination& inclination,
                             double applied_torque) const;

  const ExternalTorqueEstimate& estimate() const { return estimate_; }

 private:
  ExternalTorqueObserverParams params_;
  door_model::SwingDoorModel model_;
  ExternalTorqueEstimate estimate_;
  bool primed_ = false;
  std::int64_t last_stamp_ns_ = 0;
};

}  // namespace activedoor::state_estimation
