// The impedance control law of manual operation (thesis 5.2.5): the virtual door impedance
// (5.14) and the model feed-forward (5.13) give the desired actuator torque about the hinge,
//   tau_r = tau_imp + tau_fwd                                                        (5.20)
// and one of four schemes turns it into the torque command tau_c (our drive is a hinge
// torque source, so the actuator Jacobian of (5.20) is 1 and forces are hinge torques):
//   kOpenLoopForce             tau_c = tau_r                                          (5.20)
//   kForceFeedbackPd           tau_c = tau_r + K_p e + K_d de/dt, e = tau_r - tau_a   (5.21)
//                              tau_a = measured actuator torque (force sensor); without a
//                              measurement in a cycle the PD part is 0 (open loop).
//   kPositionBasedForceFeedback  admittance  Theta' phi_ddot_r + d' phi_dot_r = tau_r - tau_a
//                              (5.22); tau_a measured, or the previous command when there is
//                              no force sensor; a PD motion controller with acceleration
//                              feed-forward and gravity linearisation tracks phi_r.
//   kPositionBasedForceObserver  admittance  m_rel J phi_ddot_r + d'_D phi_dot_r
//                              = tau_imp + tau_ext (5.23), tau_ext from the torque observer
//                              (door_estimate.external_torque); PD motion controller with
//                              gravity linearisation, no acceleration feed-forward. The
//                              admittance renders the mass, so tau_mass and the inertia
//                              feed-forward are left out of tau_imp here.
// The haptic collision rendering (collision_rendering.h) adds to tau_r; like the door stop it
// bypasses the admittance of the position-based schemes while it acts.
// In both position-based schemes the variable door stop takes over while it acts: tau_c =
// tau_r as in the torque schemes, and the admittance restarts from the door's state once the
// stop has let go. Collision avoidance must not depend on how well the motion controller
// tracks a reference, and the stop's torque must not reach the drive twice (directly and
// through the admittance), which made its rebound brake ring.
// Motion controller gains follow (5.11)-(5.12): K_p = omega^2, K_d = 2 omega (= 2 sqrt(K_p)),
// scaled by the door inertia J. While the door stop asks for its full brake, tau_c is
// -torque_limit in every scheme. tau_c is limited to +-torque_limit; the expected motor
// current of the spindle for tau_c follows from the inverse actuator model (5.10).
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "activedoor/door_model/swing_door_model.h"
#include "activedoor/impedance_control/collision_rendering.h"
#include "activedoor/impedance_control/inverse_actuator_model.h"
#include "activedoor/impedance_control/model_feed_forward.h"
#include "activedoor/impedance_control/virtual_door_impedance.h"

namespace activedoor::impedance_control {

enum class Scheme {
  kOpenLoopForce,
  kForceFeedbackPd,
  kPositionBasedForceFeedback,
  kPositionBasedForceObserver,
};
// "open_loop_force", "force_feedback_pd", "position_based_force_feedback",
// "position_based_force_observer".
const char* ToString(Scheme scheme);
std::optional<Scheme> ParseScheme(const std::string& name);

struct ForceFeedbackParams {
  double kp = 0.5;                   // [1] K_p of (5.21), low gain
  double kd = 0.002;                 // [s] K_d of (5.21)
  double derivative_filter = 0.005;  // [s] time constant of the low-pass on de/dt
};

struct AdmittanceParams {
  double bandwidth = 10.0;         // [rad/s] omega of the motion controller
  double actuator_inertia = 0.05;  // [kg m^2] m_Theta, acceleration feed-forward of (5.22)
  double actuator_admittance_inertia = 2.0;  // [kg m^2] Theta' of (5.22)
  double actuator_admittance_damping = 3.0;  // [N m s/rad] d' of (5.22) (500 N s/m at the rod)
  double door_damping = 2.0;                 // [N m s/rad] d'_D of (5.23)
  double max_reference_error = 0.1;          // [rad] phi_r is kept this close to phi (no windup)
};

struct ImpedanceControllerParams {
  Scheme scheme = Scheme::kForceFeedbackPd;
  ModelFeedForwardParams feed_forward;
  VirtualDoorImpedanceParams impedance;
  ForceFeedbackParams force_feedback;
  AdmittanceParams admittance;
  InverseActuatorModelParams actuator;
  CollisionRenderingParams collision;
  double torque_limit = 50.0;  // [N m]
};

// Empty when usable, else the parameter, its value and the rule.
std::string CheckImpedanceControllerParams(const ImpedanceControllerParams& p);

struct ControllerInput {
  DoorState state;
  double obstacle_position = std::numeric_limits<double>::infinity();  // [rad] phi_obs
  double external_torque = 0.0;  // [N m] observer estimate tau_ext
  // The nearest obstacle for the haptic collision rendering (default: none); tau_ext stands
  // for the user's hand in its safety bound.
  ObstacleProximity obstacle;
  std::optional<double> measured_actuator_torque;  // [N m] tau_a from the force sensor
  double dt = 1e-3;                                // [s] since the previous cycle
};

struct ControllerOutput {
  double torque = 0.0;          // [N m] tau_c after the limit
  double desired_torque = 0.0;  // [N m] tau_r (includes `collision`)
  double collision = 0.0;       // [N m] haptic collision rendering (collision_rendering.h)
  bool saturated = false;
  bool full_brake = false;  // the door stop asked for the drive's full brake against opening
  FeedForwardTorques feed_forward;
  ImpedanceTorques impedance;
  double reference_position = 0.0;  // [rad] admittance phi_r (position-based schemes)
  double expected_current = 0.0;    // [A] spindle motor current for tau_c (5.10)
};

class ImpedanceController {
 public:
  // `params` must pass CheckImpedanceControllerParams, `profile` CheckUserProfile.
  ImpedanceController(const door_model::SwingDoorModel& model,
                      const ImpedanceControllerParams& params, const UserProfile& profile);

  ControllerOutput Step(const ControllerInput& input);
  // Forget notch, stop, admittance and filter states (the law was inactive).
  void Reset();

  void SetProfile(const UserProfile& profile) { profile_ = profile; }
  void SetScheme(Scheme scheme);
  const UserProfile& profile() const { return profile_; }
  Scheme scheme() const { return params_.scheme; }
  const ImpedanceControllerParams& params() const { return params_; }
  const VirtualDoorImpedance& impedance() const { return impedance_; }
  const InverseActuatorModel& actuator_model() const { return actuator_; }
  const CollisionRendering& collision_rendering() const { return collision_; }
  const door_model::SwingDoorModel& model() const { return model_; }

 private:
  double ForceFeedback(double desired, const ControllerInput& in);
  double PositionBased(double admittance_torque, const ControllerInput& in, bool acceleration_ff);

  door_model::SwingDoorModel model_;
  ImpedanceControllerParams params_;
  UserProfile profile_;
  ModelFeedForward feed_forward_;
  VirtualDoorImpedance impedance_;
  InverseActuatorModel actuator_;
  CollisionRendering collision_;
  // force feedback
  bool have_error_ = false;
  double previous_error_ = 0.0;
  double error_rate_ = 0.0;
  // admittance reference
  bool have_reference_ = false;
  double reference_position_ = 0.0;
  double reference_velocity_ = 0.0;
  double last_command_ = 0.0;
};

}  // namespace activedoor::impedance_control
