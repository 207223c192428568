// The impedance law in a closed loop with the simulator's detailed plant (sim/models: detent,
// ventilation, packing, end stop, stick/slip, latch; params of swing_door_bmw3_like.yaml) and
// a user torque. The drive is the ideal hinge torque source the drive ECU is, behind a limit
// and a rate limit like the hal's safety gate (50 Nm, 2000 Nm/s). The "estimator" is the true
// state with the acceleration of the previous cycle (one cycle late, as an estimate would be).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "activedoor/door_model/swing_door_model.h"
#include "activedoor/impedance_control/impedance_controller.h"
#include "activedoor/sim/door_actuator.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/swing_door_plant.h"

namespace activedoor::impedance_control::testing {

inline constexpr double kDt = 1e-3;
inline constexpr double kDeg = 3.14159265358979 / 180.0;

class HingeTorqueDrive final : public sim::DoorActuator {
 public:
  void SetCommand(double torque) override { torque_ = torque; }
  sim::ActuatorEffect Effect(const sim::DoorMotion&) const override { return {torque_, 0, 0}; }
  void Advance(double, const sim::DoorMotion&) override {}

 private:
  double torque_ = 0.0;
};

inline sim::SwingDoorParams PlantParams() {
  auto p = sim::LoadSwingDoorParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) +
                                    "/swing_door_bmw3_like.yaml");
  if (!p) throw std::runtime_error(p.message());
  return *p;
}

// The nominal model the controller uses, built from the same file (mass, inertia, hinge, COG).
inline door_model::SwingDoorModel NominalModel(const sim::SwingDoorParams& p) {
  door_model::SwingDoorModelParams m;
  m.mass = p.mass;
  m.inertia = p.inertia;
  m.hinge_lower = p.hinge_lower;
  m.hinge_upper = p.hinge_upper;
  m.cog = p.cog;
  m.hinge_friction = p.friction.dynamic_torque;
  return door_model::SwingDoorModel(m);
}

struct Loop {
  sim::SwingDoorParams params = PlantParams();
  door_model::SwingDoorModel model = NominalModel(params);
  HingeTorqueDrive* drive = nullptr;
  std::optional<sim::SwingDoorPlant> plant;
  std::optional<ImpedanceController> controller;
  door_model::Inclination inclination;
  double obstacle = 10.0;  // [rad] phi_obs
  double previous_acceleration = 0.0;
  double previous_user = 0.0;
  double sent = 0.0;               // [N m] after limit and rate limit
  double torque_limit = 50.0;      // [N m] hal default
  double rate_limit = 2000.0;      // [N m/s] hal default
  bool control = true;             // false: the actuator is off (passive door)
  double actuator_friction = 0.0;  // [N m] Coulomb friction of a real drive, against the motion
  double delivered = 0.0;          // [N m] what the drive puts on the door (its force sensor)
  ControllerOutput last;
  double time = 0.0;
  // The nearest obstacle for the collision rendering at the door's angle (none if empty).
  std::function<ObstacleProximity(double angle)> proximity;

  explicit Loop(ImpedanceControllerParams cp = {}, UserProfile profile = {}, double angle = 0.5) {
    auto d = std::make_unique<HingeTorqueDrive>();
    drive = d.get();
    auto p = sim::SwingDoorPlant::Create(params, std::move(d));
    if (!p) throw std::runtime_error(p.message());
    plant.emplace(std::move(*p));
    plant->Reset({angle, 0.0, false});
    EXPECT_EQ(CheckImpedanceControllerParams(cp), "");
    controller.emplace(model, cp, profile);
  }

  void Incline(double pitch, double roll) {
    inclination = {pitch, roll};
    plant->SetVehicleInclination({pitch, roll});
  }

  double angle() const { return plant->state().angle; }
  double velocity() const { return plant->state().velocity; }

  // One 1 kHz cycle with the user torque [N m] about the hinge.
  void Step(double user_torque) {
    ControllerInput in;
    in.state = {angle(), velocity(), previous_acceleration, inclination};
    in.obstacle_position = obstacle;
    if (proximity) in.obstacle = proximity(angle());
    in.external_torque = previous_user;       // an ideal observer, one cycle late
    in.measured_actuator_torque = delivered;  // the force sensor at the drive's output
    in.dt = kDt;
    last = controller->Step(in);
    const double wanted = control ? std::clamp(last.torque, -torque_limit, torque_limit) : 0.0;
    sent = std::clamp(wanted, sent - rate_limit * kDt, sent + rate_limit * kDt);
    const double v = velocity();
    delivered = sent - (v > 0 ? actuator_friction : v < 0 ? -actuator_friction : 0.0);
    plant->Step(kDt, {.user_torque = user_torque, .actuator_command = delivered});
    previous_acceleration = plant->acceleration();
    previous_user = user_torque;
    time += kDt;
  }
};

}  // namespace activedoor::impedance_control::testing
