// Inverse model of the spindle actuator (thesis 5.2.2.3, Eq. (5.10)): the motor current for a
// desired actuator effort at the current motion,
//   I = F_a / (c_m eta r) + I_0(x_dot),  I_0 = (F_c s(x_dot) + b x_dot) / (c_m eta_mot r)
//   eta = eta_mot while the motor drives the door (F_a x_dot >= 0), 1 / eta_gen while the
//         door back-drives it, blended linearly over |x_dot| < v_b (finite slope, Fig. 5.16)
//   s(x_dot) = clamp(x_dot / v_b, -1, 1): the Coulomb term gets the same finite slope, so
//         the current is continuous in the speed (the simulator's drive uses sign(x_dot);
//         the two agree for |x_dot| >= v_b)
// with the spindle kinematics of (5.5)-(5.7): F_a = tau_a / (dx/dphi), x_dot = (dx/dphi)
// phi_dot, x = sqrt(l_a^2 + l_c^2 - 2 l_a l_c cos(phi + phi_0)) - l_m. Defaults are the
// values of sim/params/spindle_actuator.yaml. The current is not limited here.
#pragma once

#include <string>

namespace activedoor::impedance_control {

struct InverseActuatorModelParams {
  double la = 0.400;                      // [m] hinge to the rod's door joint
  double lc = 0.076;                      // [m] hinge to the rod's column joint
  double lm = 0.360;                      // [m] rod length with the door closed
  double ratio = 166.0;                   // [rad/m] r, motor angle per metre of stroke
  double torque_constant = 0.30;          // [N m/A] c_m
  double efficiency_motoring = 0.65;      // [1]
  double efficiency_generating = 0.45;    // [1]
  double efficiency_blend_speed = 0.002;  // [m/s] v_b
  double coulomb_friction = 30.0;         // [N] F_c
  double viscous_friction = 150.0;        // [N s/m] b
};

// Empty when usable, else the field, its value and the rule.
std::string CheckInverseActuatorModelParams(const InverseActuatorModelParams& p);

class InverseActuatorModel {
 public:
  explicit InverseActuatorModel(const InverseActuatorModelParams& params);

  double StrokeRate(double phi) const;  // dx/dphi [m/rad]
  // Motor current [A] for the hinge torque tau_a [N m] at door angle phi and speed phi_dot.
  double Current(double hinge_torque, double phi, double phi_dot) const;
  // The same from rod force [N] and rod speed [m/s].
  double CurrentForRodForce(double rod_force, double stroke_speed) const;
  double MotorSpeed(double phi, double phi_dot) const;  // [rad/s] motor side

  const InverseActuatorModelParams& params() const { return p_; }

 private:
  double Stroke(double phi) const;
  InverseActuatorModelParams p_;
  double phi0_ = 0.0;
};

}  // namespace activedoor::impedance_control
