// The simulator's detailed swing door (sim/params/swing_door_bmw3_like.yaml: detent,
// ventilation, packing, end stop, stick/slip friction) behind an ideal hinge torque source with
// a holding brake, as the simulated drive ECU presents it. The controllers under test see the
// door only through DoorFeedback, one control period late like a real loop.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "activedoor/motion_control/motion_controller.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/swing_door_plant.h"

namespace activedoor::motion_control::testing {

inline constexpr double kControlPeriod = 1e-3;  // [s]

class HingeTorqueSource final : public sim::DoorActuator {
 public:
  void SetCommand(double torque) override { torque_ = torque; }
  void set_brake(bool engaged) { brake_ = engaged; }
  sim::ActuatorEffect Effect(const sim::DoorMotion& /*motion*/) const override {
    return {.torque = brake_ ? 0.0 : torque_,
            .dry_friction = brake_ ? kBrakeTorque : 0.0,
            .damping = 0.0};
  }
  void Advance(double /*dt*/, const sim::DoorMotion& /*motion*/) override {}
  static constexpr double kBrakeTorque = 40.0;  // [N m] as the simulated drive ECU's brake

 private:
  double torque_ = 0.0;
  bool brake_ = false;
};

inline sim::SwingDoorParams LoadDoorParams() {
  auto params = sim::LoadSwingDoorParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) +
                                         "/swing_door_bmw3_like.yaml");
  EXPECT_TRUE(params) << params.message();
  return params ? *params : sim::SwingDoorParams{};
}

struct SimulatedDoor {
  explicit SimulatedDoor(double angle, double velocity = 0.0,
                         const sim::SwingDoorParams& params = LoadDoorParams())
      : plant(Make(params)) {
    plant.Reset({.angle = angle, .velocity = velocity, .latched = false});
  }

  static sim::SwingDoorPlant Make(const sim::SwingDoorParams& params) {
    auto drive = std::make_unique<HingeTorqueSource>();
    auto plant = sim::SwingDoorPlant::Create(params, std::move(drive));
    EXPECT_TRUE(plant) << plant.message();
    return std::move(*plant);
  }

  HingeTorqueSource& drive() { return *static_cast<HingeTorqueSource*>(plant.actuator()); }
  DoorFeedback Feedback() const {
    return {.position = plant.state().angle, .velocity = plant.state().velocity, .inclination = {}};
  }
  // One control period with `torque` held.
  void Step(double torque, double user_torque = 0.0) {
    plant.Step(kControlPeriod, {.user_torque = user_torque, .actuator_command = torque});
    time += kControlPeriod;
  }

  sim::SwingDoorPlant plant;
  double time = 0.0;  // [s]
};

}  // namespace activedoor::motion_control::testing
