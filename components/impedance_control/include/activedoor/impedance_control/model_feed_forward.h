// Model feed-forward of manual operation (thesis 5.2.4.2, Eq. (5.13)):
//   tau_fwd = c J phi_ddot - tau_G(phi, inclination)                              [N m]
// Gravity (from the measured vehicle inclination) is compensated fully, so the inclination of
// the car does not change what the user feels; the inertia J only by the fraction c (~40 %:
// more acceleration feedback made the loop unstable); the hinge's Coulomb friction is left
// uncompensated on purpose (it keeps the loop stable and the door from drifting). There is no
// Coriolis term N for one rotational DOF with constant inertia. The actuator's own friction
// (Ff2) is a matter of the inverse actuator model (5.10), not of this torque.
#pragma once

#include "activedoor/door_model/swing_door_model.h"
#include "activedoor/impedance_control/door_state.h"

namespace activedoor::impedance_control {

struct ModelFeedForwardParams {
  double inertia_compensation = 0.4;  // [1] c, fraction of J compensated, in [0, 0.9]
};

struct FeedForwardTorques {
  double gravity = 0.0;  // [N m] -tau_G
  double inertia = 0.0;  // [N m] c J phi_ddot
  double Total() const { return gravity + inertia; }
};

class ModelFeedForward {
 public:
  ModelFeedForward(const door_model::SwingDoorModel& model, const ModelFeedForwardParams& params)
      : model_(model), params_(params) {}

  FeedForwardTorques Torque(const DoorState& state) const;

  const ModelFeedForwardParams& params() const { return params_; }

 private:
  door_model::SwingDoorModel model_;
  ModelFeedForwardParams params_;
};

}  // namespace activedoor::impedance_control
