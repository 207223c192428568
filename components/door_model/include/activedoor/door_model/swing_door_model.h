// The controllers' and the estimator's nominal model of a 1-DOF swing door: what the door ECU
// believes about the door it moves (thesis 5.2.2, Eq. (5.8), gravity of Eq. (4.5)). It is not
// the simulator's plant: the plant carries detent, ventilation, packing and end stop, which the
// control laws deliberately leave uncompensated (5.2.4.2).
//
//   J phi_ddot = tau_G(phi, inclination) + tau_A + tau_ext - tau_F sign(phi_dot)
//   tau_G      = m l_CG (g.e2 cos(phi) - g.e1 sin(phi))            [N m], opening positive
// with e1 the closed-door direction hinge -> centre of gravity (perpendicular to the hinge
// axis a), e2 = -a x e1, and g the gravity vector in the car frame for the measured vehicle
// pitch and roll. A one-axis accelerometer at lever r, tangential to the swing, reads
//   y = r phi_ddot - g . t(phi),  g . t(phi) = g.e2 cos(phi) - g.e1 sin(phi).
#pragma once

#include <Eigen/Core>

namespace activedoor::door_model {

inline constexpr double kGravity = 9.81;  // [m/s^2]

// Vehicle attitude as the 2-axis inclination sensor reports it.
struct Inclination {
  double pitch = 0.0;  // [rad] > 0: nose down
  double roll = 0.0;   // [rad] > 0: left (driver's door) side down
};

// Defaults: the BMW-3-like driver's door (mass, inertia, hinge and centre of gravity of
// thesis Tab. B.1/B.3; car frame x rearward, y right, z up).
struct SwingDoorModelParams {
  double mass = 26.0;                                                   // [kg]
  double inertia = 14.38;                                               // [kg m^2] about the hinge
  Eigen::Vector3d hinge_lower = Eigen::Vector3d(0.6931, -0.8578, 0.1375);  // [m]
  Eigen::Vector3d hinge_upper = Eigen::Vector3d(0.6959, -0.8495, 0.4574);  // [m]
  Eigen::Vector3d cog = Eigen::Vector3d(1.3384, -0.7919, 0.4261);          // [m] door closed
  double hinge_friction = 4.0;      // [N m] dynamic Coulomb friction (4.2.1.10)
  double accelerometer_lever = 1.0; // [m] hinge to the handle accelerometer
};

class SwingDoorModel {
 public:
  explicit SwingDoorModel(const SwingDoorModelParams& params = {});

  double inertia() const { return params_.inertia; }  // [kg m^2] J
  double cog_lever() const { return lever_; }          // [m] l_CG
  const SwingDoorModelParams& params() const { return params_; }

  // g . t(phi) [m/s^2] and its derivative by phi, for the inclination given.
  double TangentialGravity(double phi, const Inclination& inclination) const;
  double TangentialGravitySlope(double phi, const Inclination& inclination) const;
  // tau_G [N m] and d tau_G / d phi [N m/rad].
  double GravityTorque(double phi, const Inclination& inclination) const;
  double GravityTorqueSlope(double phi, const Inclination& inclination) const;
  // The accelerometer's reading for a door at phi with angular acceleration phi_ddot [m/s^2].
  double AccelerometerReading(double phi, double phi_ddot, const Inclination& inclination) const;

 private:
  // Gravity components along e1 and e2 [m/s^2].
  Eigen::Vector2d GravityInDoorPlane(const Inclination& inclination) const;

  SwingDoorModelParams params_;
  Eigen::Vector3d e1_;
  Eigen::Vector3d e2_;
  double lever_ = 0.0;
};

}  // namespace activedoor::door_model
