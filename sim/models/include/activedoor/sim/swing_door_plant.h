// Simulated 1-DOF swing door: the detailed model of thesis 4.2.1 with an optional actuator,
// integrated with sub-steps and the stick/slip rule of 4.2.1.5.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/door_actuator.h"
#include "activedoor/sim/door_contact.h"
#include "activedoor/sim/door_torques.h"
#include "activedoor/sim/swing_door_model.h"

namespace activedoor::sim {

struct SwingDoorState {
  double angle = 0.0;     // [rad] phi, 0 = closed, opening positive
  double velocity = 0.0;  // [rad/s]
  bool latched = false;   // held by the lock at the latch angle
};

struct SwingDoorInput {
  double user_torque = 0.0;       // [N m] tau_U about the hinge, opening positive
  double actuator_command = 0.0;  // actuator unit (see DoorActuator::SetCommand)
};

// Equation of motion (Eq. (4.3)-(4.4) with Eq. (5.8)'s inertia of the actuated door):
//   M(phi) phi_ddot + 1/2 M'(phi) phi_dot^2 = tau_smooth(phi, phi_dot) + tau_A + tau_U + tau_F
//   M(phi) = I_zz + M_A(phi)
// tau_smooth holds detent (mean), gravity, ventilation, packing and end stop. The dry
// friction tau_F (hinge, detent hysteresis, actuator) follows 4.2.1.5, held constant over a
// sub-step: a door at rest stays at rest while |sum of the other torques| <= the static level;
// otherwise it slides against the dynamic level, and it comes to rest again when its speed
// crosses zero within a sub-step. Between those events the motion is integrated with RK4 on
// sub-steps of at most params.max_substep (0.25 ms by default, so a 1 kHz step takes four):
// the stiffest element, the end stop (5000 N m/rad against 14.4 kg m^2, 19 rad/s) or the
// packing near closed, is then resolved with omega h < 0.02, and stick/slip cannot chatter
// because friction never reverses the motion within a sub-step.
// Contacts with obstacles (door_contact.h) join tau_smooth: they are functions of (phi, phi_dot)
// evaluated at every RK4 stage, and a door at rest against an obstacle is held there by the
// same stick/slip rule as anywhere else.
// The lock catches the door when it reaches the latch angle while closing.
class SwingDoorPlant {
 public:
  static runtime::Expected<SwingDoorPlant> Create(const SwingDoorParams& params,
                                                  std::unique_ptr<DoorActuator> actuator = {});

  void Reset(const SwingDoorState& state);
  void SetVehicleInclination(const VehicleInclination& inclination);
  // Opens the lock; the packing then pushes the door off the latch if it can overcome friction.
  void Unlatch() { state_.latched = false; }

  // Advances by dt [s] with the input held constant. `contacts`: the obstacles the door may
  // touch during the step (door_contact.h); their torque is evaluated at every RK4 stage, so
  // stiff contact is integrated like the end stop.
  void Step(double dt, const SwingDoorInput& input, std::span<const DoorContact> contacts = {});

  const SwingDoorState& state() const { return state_; }
  double acceleration() const { return acceleration_; }  // [rad/s^2] mean over the last Step
  bool sticking() const { return sticking_; }
  // The torque terms at the end of the last sub-step.
  const DoorTorques& torques() const { return torques_; }
  // [N] per contact of the last Step's input: the largest normal force over its sub-steps.
  const std::vector<double>& contact_forces() const { return contact_forces_; }
  double Inertia() const;          // [kg m^2] M(phi) at the current angle
  double KineticEnergy() const;    // [J]
  double PotentialEnergy() const;  // [J]

  const SwingDoorModel& model() const { return model_; }
  DoorActuator* actuator() { return actuator_.get(); }
  const DoorActuator* actuator() const { return actuator_.get(); }

 private:
  SwingDoorPlant(SwingDoorModel model, std::unique_ptr<DoorActuator> actuator);
  void SubStep(double h, double user_torque, std::span<const DoorContact> contacts);
  double ContactTorque(std::span<const DoorContact> contacts, double phi, double v) const;
  double Inertia(double phi) const;
  double InertiaSlope(double phi) const;
  void Record(const ActuatorEffect& effect, double friction, double user_torque,
              std::span<const DoorContact> contacts);

  SwingDoorModel model_;
  std::unique_ptr<DoorActuator> actuator_;
  SwingDoorState state_;
  bool sticking_ = true;
  double acceleration_ = 0.0;
  DoorTorques torques_;
  std::vector<double> contact_forces_;
};

}  // namespace activedoor::sim
