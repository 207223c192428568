// Contact of a 1-DOF door with an obstacle, as the plant integrates it.
//
// The gap g [m] between the door and an obstacle (signed distance of their nearest points,
// < 0: penetration) is measured at an angle phi0 and linearised about it for one step,
//   g(phi) = gap + slope (phi - phi0),   slope = dg/dphi [m/rad],
// which is exact to first order over the few milliradians a door moves in a step; the world
// measures it anew every step. slope is the contact point's lever projected on the contact
// normal: |slope| <= the distance of the contact point from the hinge axis.
//
// Normal force, Hunt-Crossley with a linear spring, on the penetration delta = -g > 0:
//   F = max(0, k delta (1 + alpha delta_dot)),   delta_dot = -slope phi_dot,
// and its torque about the hinge is the generalised force of the gap, tau = F slope (F does
// work F dg). The spring part is the gradient of V = k delta^2 / 2, so it stores and returns
// energy exactly; the damping part k alpha delta delta_dot^2 >= 0 only dissipates, vanishes
// at first touch (no force step, unlike a spring-damper) and the clip keeps F from pulling.
// Effective restitution is therefore <= 1 for every alpha >= 0; for alpha = 0 it is 1. It
// depends on alpha v alone (v the speed into the obstacle at first touch; scale time by
// sqrt(m / k)): 0.75, 0.59, 0.41, 0.31 at alpha v = 0.5, 1, 2, 3.
//
// Stiffness and time step: against the door inertia I the contact is a spring of
// k slope^2 about the hinge, omega = |slope| sqrt(k / I); with k = 1e6 N/m, a 1.3 m lever
// and 14.4 kg m^2, omega = 340 rad/s and the plant's 0.25 ms RK4 sub-steps resolve it with
// omega h = 0.09. kMaxContactStiffness gives omega h = 0.9 for that door at a 2 m lever,
// inside RK4's stability limit of 2.8 (a door of a quarter of that inertia: 1.8).
#pragma once

namespace activedoor::sim {

inline constexpr double kMaxContactStiffness = 1e7;  // [N/m]

struct ContactGap {
  double angle = 0.0;  // [rad] phi0, where the gap was measured
  double gap = 0.0;    // [m] at phi0, < 0: penetration
  double slope = 0.0;  // [m/rad] dg/dphi at phi0
};

struct ContactMaterial {
  double stiffness = 0.0;    // [N/m] k
  double dissipation = 0.0;  // [s/m] alpha, Hunt-Crossley damping per unit penetration rate
};

struct DoorContact {
  ContactGap gap;
  ContactMaterial material;

  double Gap(double phi) const { return gap.gap + gap.slope * (phi - gap.angle); }
  // [N] >= 0, on the obstacle along the contact normal.
  double NormalForce(double phi, double phi_dot) const {
    const double delta = -Gap(phi);
    if (delta <= 0) return 0.0;
    const double delta_dot = -gap.slope * phi_dot;
    const double f = material.stiffness * delta * (1.0 + material.dissipation * delta_dot);
    return f > 0 ? f : 0.0;
  }
  // [N m] about the hinge, opening positive.
  double HingeTorque(double phi, double phi_dot) const {
    return NormalForce(phi, phi_dot) * gap.slope;
  }
  // [J] stored in the spring part.
  double Potential(double phi) const {
    const double delta = -Gap(phi);
    return delta > 0 ? 0.5 * material.stiffness * delta * delta : 0.0;
  }
};

}  // namespace activedoor::sim
