#include "activedoor/impedance_control/inverse_actuator_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace activedoor::impedance_control {

std::string CheckInverseActuatorModelParams(const InverseActuatorModelParams& p) {
  std::ostringstream s;
  if (!(p.la > 0 && p.lc > 0 && p.lm > std::abs(p.la - p.lc) && p.lm < p.la + p.lc)) {
    s << "inverse actuator model: la = " << p.la << ", lc = " << p.lc << ", lm = " << p.lm
      << " do not form a triangle (need |la - lc| < lm < la + lc)";
  } else if (!(p.ratio > 0 && p.torque_constant > 0)) {
    s << "inverse actuator model: ratio = " << p.ratio
      << " and torque_constant = " << p.torque_constant << " must be > 0";
  } else if (!(p.efficiency_motoring > 0 && p.efficiency_motoring <= 1 &&
               p.efficiency_generating > 0 && p.efficiency_generating <= 1)) {
    s << "inverse actuator model: efficiencies " << p.efficiency_motoring << ", "
      << p.efficiency_generating << " must lie in (0, 1]";
  } else if (!(p.efficiency_blend_speed > 0 && p.coulomb_friction >= 0 &&
               p.viscous_friction >= 0)) {
    s << "inverse actuator model: efficiency_blend_speed = " << p.efficiency_blend_speed
      << " must be > 0, frictions >= 0";
  }
  return s.str();
}

InverseActuatorModel::InverseActuatorModel(const InverseActuatorModelParams& params) : p_(params) {
  const double c = (p_.la * p_.la + p_.lc * p_.lc - p_.lm * p_.lm) / (2.0 * p_.la * p_.lc);
  phi0_ = std::acos(std::clamp(c, -1.0, 1.0));  // x(0) = 0
}

double InverseActuatorModel::Stroke(double phi) const {
  return std::sqrt(p_.la * p_.la + p_.lc * p_.lc - 2.0 * p_.la * p_.lc * std::cos(phi + phi0_)) -
         p_.lm;
}

double InverseActuatorModel::StrokeRate(double phi) const {
  return p_.la * p_.lc * std::sin(phi + phi0_) / (p_.lm + Stroke(phi));
}

double InverseActuatorModel::CurrentForRodForce(double force, double speed) const {
  const double s = force >= 0 ? speed : -speed;
  const double w = std::clamp(-s / p_.efficiency_blend_speed, 0.0, 1.0);  // 1: generating
  const double eta = (1.0 - w) * p_.efficiency_motoring + w / p_.efficiency_generating;
  // The Coulomb part with the same finite slope over |x_dot| < v_b: a noisy speed estimate
  // around zero must not make the current jump by F_c / (c_m eta r) (Fig. 5.16).
  const double sign = std::clamp(speed / p_.efficiency_blend_speed, -1.0, 1.0);
  const double friction = p_.coulomb_friction * sign + p_.viscous_friction * speed;
  const double no_load = friction / (p_.torque_constant * p_.efficiency_motoring * p_.ratio);
  return force / (p_.torque_constant * eta * p_.ratio) + no_load;
}

double InverseActuatorModel::Current(double torque, double phi, double phi_dot) const {
  const double rate = StrokeRate(phi);
  return CurrentForRodForce(torque / rate, rate * phi_dot);
}

double InverseActuatorModel::MotorSpeed(double phi, double phi_dot) const {
  return p_.ratio * StrokeRate(phi) * phi_dot;
}

}  // namespace activedoor::impedance_control
