#include "activedoor/sim/swing_door_plant.h"

#include <algorithm>
#include <cmath>

namespace activedoor::sim {
namespace {

double Sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

}  // namespace

runtime::Expected<SwingDoorPlant> SwingDoorPlant::Create(const SwingDoorParams& params,
                                                         std::unique_ptr<DoorActuator> actuator) {
  auto model = SwingDoorModel::Create(params);
  if (!model) return runtime::Error{model.message()};
  return SwingDoorPlant(std::move(*model), std::move(actuator));
}

SwingDoorPlant::SwingDoorPlant(SwingDoorModel model, std::unique_ptr<DoorActuator> actuator)
    : model_(std::move(model)), actuator_(std::move(actuator)) {
  Reset({});
}

void SwingDoorPlant::Reset(const SwingDoorState& state) {
  state_ = state;
  if (state_.latched) {
    state_.angle = model_.params().latch.angle;
    state_.velocity = 0.0;
  }
  sticking_ = state_.velocity == 0.0;
  acceleration_ = 0.0;
  contact_forces_.clear();
  torques_ = model_.Torques(state_.angle, state_.velocity);
}

void SwingDoorPlant::SetVehicleInclination(const VehicleInclination& inclination) {
  model_.SetVehicleInclination(inclination);
}

double SwingDoorPlant::Inertia(double phi) const {
  return model_.inertia() + (actuator_ ? actuator_->ReflectedInertia(phi) : 0.0);
}

double SwingDoorPlant::InertiaSlope(double phi) const {
  return actuator_ ? actuator_->ReflectedInertiaSlope(phi) : 0.0;
}

double SwingDoorPlant::Inertia() const { return Inertia(state_.angle); }

double SwingDoorPlant::KineticEnergy() const {
  return 0.5 * Inertia(state_.angle) * state_.velocity * state_.velocity;
}

double SwingDoorPlant::PotentialEnergy() const { return model_.PotentialEnergy(state_.angle); }

void SwingDoorPlant::Step(double dt, const SwingDoorInput& input,
                          std::span<const DoorContact> contacts) {
  contact_forces_.assign(contacts.size(), 0.0);
  if (!(dt > 0)) return;
  if (actuator_) actuator_->SetCommand(input.actuator_command);
  const int n = std::max(1, static_cast<int>(std::ceil(dt / model_.params().max_substep - 1e-9)));
  const double h = dt / n;
  const double v0 = state_.velocity;
  for (int i = 0; i < n; ++i) SubStep(h, input.user_torque, contacts);
  acceleration_ = (state_.velocity - v0) / dt;
}

double SwingDoorPlant::ContactTorque(std::span<const DoorContact> contacts, double phi,
                                     double v) const {
  double tau = 0.0;
  for (const DoorContact& c : contacts) tau += c.HingeTorque(phi, v);
  return tau;
}

void SwingDoorPlant::Record(const ActuatorEffect& effect, double friction, double user_torque,
                            std::span<const DoorContact> contacts) {
  torques_ = model_.Torques(state_.angle, state_.velocity);
  torques_.actuator = effect.torque - effect.damping * state_.velocity;
  torques_.friction = friction;
  torques_.user = user_torque;
  torques_.contact = ContactTorque(contacts, state_.angle, state_.velocity);
  for (std::size_t i = 0; i < contacts.size() && i < contact_forces_.size(); ++i) {
    const double f = contacts[i].NormalForce(state_.angle, state_.velocity);
    contact_forces_[i] = std::max(contact_forces_[i], f);
  }
}

void SwingDoorPlant::SubStep(double h, double user_torque, std::span<const DoorContact> contacts) {
  const DoorMotion start{state_.angle, state_.velocity};
  if (state_.latched) {
    if (actuator_) actuator_->Advance(h, {state_.angle, 0.0});
    Record({}, 0.0, user_torque, contacts);
    return;
  }
  const ActuatorEffect effect = actuator_ ? actuator_->Effect(start) : ActuatorEffect{};
  const double static_level = model_.StaticFriction(start.angle) + effect.dry_friction;
  const double dynamic_level = model_.DynamicFriction(start.angle) + effect.dry_friction;
  const double driving = effect.torque + user_torque;

  double direction = Sign(start.velocity);
  if (sticking_) {
    // 4.2.1.5: at rest the door moves only if the other torques overcome static friction.
    const double others =
        model_.SmoothTorque(start.angle, 0.0) + driving + ContactTorque(contacts, start.angle, 0.0);
    if (std::abs(others) <= static_level) {
      if (actuator_) actuator_->Advance(h, start);
      Record(effect, -others, user_torque, contacts);
      return;
    }
    direction = Sign(others);
    sticking_ = false;
  }
  const double friction = -direction * dynamic_level;

  // RK4 on (phi, phi_dot) with friction and the actuator held over the sub-step.
  const auto accel = [&](double phi, double v) {
    const double tau = model_.SmoothTorque(phi, v) + ContactTorque(contacts, phi, v) + driving -
                       effect.damping * v + friction - 0.5 * InertiaSlope(phi) * v * v;
    return tau / Inertia(phi);
  };
  const double p0 = start.angle;
  const double v0 = start.velocity;
  const double a1 = accel(p0, v0);
  const double v1 = v0 + 0.5 * h * a1;
  const double a2 = accel(p0 + 0.5 * h * v0, v1);
  const double v2 = v0 + 0.5 * h * a2;
  const double a3 = accel(p0 + 0.5 * h * v1, v2);
  const double v3 = v0 + h * a3;
  const double a4 = accel(p0 + h * v2, v3);
  state_.angle = p0 + h / 6.0 * (v0 + 2.0 * v1 + 2.0 * v2 + v3);
  state_.velocity = v0 + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);

  // Friction may stop the door but never reverse it: a zero crossing ends the slip phase.
  if (static_level > 0 && direction * state_.velocity <= 0) {
    state_.velocity = 0.0;
    sticking_ = true;
  }
  const LatchParams& latch = model_.params().latch;
  if (latch.enabled && state_.angle <= latch.angle && state_.velocity <= 0) {
    state_.angle = latch.angle;
    state_.velocity = 0.0;
    state_.latched = true;
    sticking_ = true;
  }
  if (actuator_) actuator_->Advance(h, {state_.angle, state_.velocity});
  Record(effect, friction, user_torque, contacts);
}

}  // namespace activedoor::sim
