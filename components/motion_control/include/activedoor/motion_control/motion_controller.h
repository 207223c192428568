// The motion-control law of the automatic modes (thesis 5.2.3.3, App. C.1): PD control with
// acceleration feed-forward gives the commanded acceleration (5.11)
//   phiddot_c = phiddot_r + Kp (phi_r - phi) + Kd (phidot_r - phidot),  Kd = 2 sqrt(Kp)
// (critical damping: the error obeys e'' + 2 w e' + w^2 e = 0 with w = sqrt(Kp)), and the
// nominal door model linearises the loop (5.12):
//   tau = J phiddot_c - tau_G(phi, inclination) + tau_F s(phidot_r)
// with J and tau_G of door_model::SwingDoorModel (J phiddot = tau_G + tau_A - tau_F sign(phidot))
// and the hinge's Coulomb friction tau_F compensated along the reference velocity: s() rises
// linearly from -1 to 1 over +-friction_speed_band, so a door held at rest gets no friction
// torque (its static friction helps holding) and the compensation never chatters with the
// noise of a measured velocity. The result is clipped to +-torque_limit.
#pragma once

#include <string>

#include "activedoor/door_model/swing_door_model.h"
#include "activedoor/motion_control/trajectory.h"

namespace activedoor::motion_control {

struct MotionControllerParams {
  // [1/s^2] w^2. 225 gives w = 15 rad/s (2.4 Hz): the detent torque of up to 14 N m of a
  // typical door leaves 14 / (14.38 * 225) = 4.3 mrad (0.25 deg) of static error, well below the
  // 0.5 deg allowed at the end of an automatic motion, and the door's first structural modes
  // (tens of Hz) stay far above the loop.
  double kp = 225.0;
  double torque_limit = 50.0;          // [N m] saturation of the commanded torque
  double friction_compensation = 1.0;  // [1] share of the model's hinge friction compensated
  double friction_speed_band = 0.02;   // [rad/s] reference speed of full compensation
};

// Empty when usable, else which parameter is wrong and why.
std::string ValidateParams(const MotionControllerParams& params);

// The door as the estimator reports it.
struct DoorFeedback {
  double position = 0.0;  // [rad] phi
  double velocity = 0.0;  // [rad/s] phidot
  door_model::Inclination inclination{};
};

struct ControlTorque {
  double torque = 0.0;                  // [N m] after saturation
  double unsaturated = 0.0;             // [N m] before it
  double commanded_acceleration = 0.0;  // [rad/s^2] phiddot_c of (5.11)
  double position_error = 0.0;          // [rad] phi_r - phi
  bool saturated = false;
};

class MotionController {
 public:
  explicit MotionController(const door_model::SwingDoorModel& model = door_model::SwingDoorModel(),
                            const MotionControllerParams& params = {});

  double kp() const { return params_.kp; }
  double kd() const { return kd_; }  // [1/s] 2 sqrt(Kp)
  const MotionControllerParams& params() const { return params_; }

  ControlTorque Compute(const ReferenceState& reference, const DoorFeedback& door) const;

 private:
  door_model::SwingDoorModel model_;
  MotionControllerParams params_;
  double kd_;
};

}  // namespace activedoor::motion_control
