// door.motion_control in lock-step with a rig that plays state estimator, state machine and
// collision model around the simulator's detailed door: the rig publishes door_estimate (the
// plant's true state, 1 kHz), door_mode and collision_state, and applies the newest
// actuator_command to the plant. Proves the component publishes only for its own laws, one
// command per estimate, and that each mode moves the simulated door as the model predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "activedoor/motion_control/motion_control.h"
#include "activedoor/motion_control/register.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/door_mode.h"
#include "simulated_door.h"
#include "test_components.h"

namespace activedoor::motion_control {
namespace {

using namespace std::chrono_literals;
constexpr double kDeg = std::numbers::pi / 180.0;

class DoorRig final : public runtime::Component {
 public:
  DoorRig(runtime::ComponentContext c, sim::SwingDoorParams params, double start_angle)
      : Component(std::move(c)), door(start_angle, 0.0, params) {}

  // Applied (published) at the next tick.
  void SetMode(msg::DoorModeState state, msg::ControlLaw law,
               std::optional<double> target = std::nullopt) {
    mode_.state(state);
    mode_.active_law(law);
    mode_.target_position(target ? msg::JointVector{*target} : msg::JointVector{});
    mode_pending_ = true;
  }
  void SetPhiObs(double phi_obs) {
    collision_.max_collision_free_position({phi_obs});
    collision_pending_ = true;
  }

  testing::SimulatedDoor door;
  double wall = -1.0;  // [rad] a stiff obstacle the collision model did not see, if > 0
  bool estimate_valid = true;
  // Gaussian noise on the estimate [rad, rad/s], drawn from the component's seeded generator.
  double position_noise = 0.0;
  double velocity_noise = 0.0;
  std::vector<msg::ActuatorCommand> commands;
  std::vector<std::uint64_t> estimate_stamps;

 private:
  void Tick() {
    if (mode_pending_) (void)mode_out_.Publish(mode_);
    if (collision_pending_) (void)collision_out_.Publish(collision_);
    mode_pending_ = collision_pending_ = false;
    double torque = 0.0;
    bool brake = false;
    if (const msg::ActuatorCommand* c = commands_.latest()) {
      brake = c->mode() == msg::ACTUATOR_MODE_BRAKE;
      if (c->mode() == msg::ACTUATOR_MODE_TORQUE) torque = c->torque()[0];
    }
    door.drive().set_brake(brake);
    const double phi = door.plant.state().angle;
    const double wall_torque =
        wall > 0.0 && phi > wall ? -2e4 * (phi - wall) - 400.0 * door.plant.state().velocity : 0.0;
    door.Step(torque, wall_torque);
    msg::DoorEstimate e;
    std::normal_distribution<double> unit(0.0, 1.0);
    e.position({door.plant.state().angle + position_noise * unit(random())});
    e.velocity({door.plant.state().velocity + velocity_noise * unit(random())});
    e.acceleration({door.plant.acceleration()});
    e.valid(estimate_valid);
    (void)estimate_out_.Publish(e);
    estimate_stamps.push_back(e.header().stamp_ns());
  }

  runtime::Output<msg::DoorEstimate> estimate_out_{*this, "door_estimate", "control"};
  runtime::Output<msg::DoorMode> mode_out_{*this, "door_mode", "state"};
  runtime::Output<msg::CollisionState> collision_out_{*this, "collision_state", "control"};
  runtime::Input<msg::ActuatorCommand> commands_{
      *this, "actuator_command", "control",
      [this](const msg::ActuatorCommand& c) { commands.push_back(c); }};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
  msg::DoorMode mode_;
  msg::CollisionState collision_;
  bool mode_pending_ = false;
  bool collision_pending_ = false;
};

struct World {
  activedoor::testing::LockstepWorld w;
  MotionControl& control;
  DoorRig& rig;

  explicit World(double start_angle, const runtime::ParameterMap& params = {},
                 sim::SwingDoorParams door = testing::LoadDoorParams())
      : control(w.Add<MotionControl>("motion_control", params)),
        rig(w.Add<DoorRig>("rig", {}, 1, door, start_angle)) {
    rig.SetMode(msg::MODE_READY, msg::LAW_IMPEDANCE_CONTROL);
    EXPECT_TRUE(w.executor.ActivateAll());
  }
  double angle() const { return rig.door.plant.state().angle; }
  double velocity() const { return rig.door.plant.state().velocity; }
};

TEST(MotionControlComponent, IsRegisteredWithItsPorts) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("door.motion_control"), nullptr);
  World world(0.35);
  std::vector<std::string> ports;
  for (const auto* p : world.control.ports()) {
    ports.push_back(p->declared_topic() + (p->is_input() ? " in " : " out ") + p->qos_class());
  }
  EXPECT_EQ(ports, (std::vector<std::string>{"door_estimate in control", "door_mode in state",
                                             "collision_state in control",
                                             "actuator_command out control"}));
}

TEST(MotionControlComponent, BadParameterCombinationIsAConfigureErrorNamingIt) {
  activedoor::testing::LockstepWorld w;
  auto c = std::make_unique<MotionControl>(w.executor.MakeContext("mc", "front_left", {}, 1));
  const runtime::Status s =
      w.executor.Add(std::move(c), {{"closing_speed", "0.5"}, {"max_velocity", "0.4"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("closing_speed"), std::string::npos) << s.message();
}

TEST(MotionControlComponent, PublishesOnlyWhileTheLawSelectsItOneCommandPerEstimate) {
  World world(0.35);
  world.w.loop.RunFor(200ms);
  EXPECT_TRUE(world.rig.commands.empty()) << "READY belongs to impedance control";

  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  world.w.loop.RunFor(5ms);  // mode delivered
  const std::size_t estimates_before = world.rig.estimate_stamps.size();
  world.rig.commands.clear();
  world.w.loop.RunFor(500ms);
  const std::size_t estimates = world.rig.estimate_stamps.size() - estimates_before;
  ASSERT_EQ(estimates, 500u);
  // The last estimate's command arrives at the rig's next tick.
  ASSERT_GE(world.rig.commands.size(), estimates - 1);
  ASSERT_LE(world.rig.commands.size(), estimates);
  for (std::size_t i = 0; i < world.rig.commands.size(); ++i) {
    const msg::ActuatorCommand& c = world.rig.commands[i];
    EXPECT_EQ(c.source(), msg::COMMAND_SOURCE_MOTION_CONTROL);
    EXPECT_EQ(c.mode(), msg::ACTUATOR_MODE_TORQUE);
    EXPECT_EQ(c.input_stamp_ns(), world.rig.estimate_stamps[estimates_before + i]) << i;
    EXPECT_EQ(c.torque_limit()[0], 50.0);
  }
  EXPECT_GT(world.angle(), 0.4) << "and the door moves";

  world.rig.SetMode(msg::MODE_HAND_MODE, msg::LAW_IMPEDANCE_CONTROL);
  world.w.loop.RunFor(5ms);
  world.rig.commands.clear();
  world.w.loop.RunFor(200ms);
  EXPECT_TRUE(world.rig.commands.empty()) << "hand mode belongs to impedance control";
  world.rig.SetMode(msg::MODE_SAFE_STATE, msg::LAW_NONE);
  world.w.loop.RunFor(200ms);
  EXPECT_TRUE(world.rig.commands.empty()) << "nobody commands in the safe state";
}

TEST(MotionControlComponent, AutoOpenReachesTheTargetWithLessThanHalfADegreeOvershoot) {
  World world(0.35);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  double max_angle = 0.0;
  for (int i = 0; i < 3500; ++i) {
    world.w.loop.RunFor(1ms);
    max_angle = std::max(max_angle, world.angle());
  }
  EXPECT_LT(max_angle, 1.0 + 0.5 * kDeg);
  EXPECT_NEAR(world.angle(), 1.0, 0.5 * kDeg);
  EXPECT_NEAR(world.velocity(), 0.0, 1e-3);
  EXPECT_FALSE(world.control.tracking_tripped());
  EXPECT_TRUE(world.control.faults().empty());
}

TEST(MotionControlComponent, PhiObsChangesReplanWithoutAJumpAndTheDoorStaysBelowIt) {
  World world(0.35);
  world.rig.SetPhiObs(1.2);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL);  // fully open
  world.w.loop.RunFor(10ms);
  ReferenceState previous = world.control.reference();
  double max_angle = 0.0;
  for (int i = 0; i < 4000; ++i) {
    if (i == 700) world.rig.SetPhiObs(0.9);  // at ~0.6 rad cruising: 0.18 rad to brake
    world.w.loop.RunFor(1ms);
    const ReferenceState& r = world.control.reference();
    ASSERT_LE(std::abs(r.position - previous.position), 0.6e-3 + 1e-9) << i;
    ASSERT_LE(std::abs(r.velocity - previous.velocity), 1.0e-3 + 1e-9) << i;
    previous = r;
    max_angle = std::max(max_angle, world.angle());
  }
  EXPECT_LT(max_angle, 0.9);
  EXPECT_NEAR(world.angle(), 0.9 - 0.005, 0.5 * kDeg) << "phi_obs - obstacle_margin";
}

TEST(MotionControlComponent, PhiObsInsideTheComfortableBrakingDistanceBrakesHarder) {
  World world(0.35);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL);
  while (world.angle() < 0.62) world.w.loop.RunFor(1ms);
  ASSERT_GT(world.velocity(), 0.55);
  // 0.1 rad ahead: at max_acceleration the door needs 0.18 rad, at stop_deceleration 0.06.
  const double phi_obs = world.angle() + 0.1;
  world.rig.SetPhiObs(phi_obs);
  double max_angle = 0.0;
  for (int i = 0; i < 2000; ++i) {
    world.w.loop.RunFor(1ms);
    max_angle = std::max(max_angle, world.angle());
  }
  EXPECT_LT(max_angle, phi_obs);
  EXPECT_NEAR(world.angle(), phi_obs - 0.005, 0.5 * kDeg);
  EXPECT_TRUE(world.control.faults().empty());
}

TEST(MotionControlComponent, PhiObsInsideEvenTheHardBrakingDistanceIsReportedAndBrakedAtTheLimit) {
  World world(0.35);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL);
  while (world.angle() < 0.62) world.w.loop.RunFor(1ms);
  const double at = world.angle();
  const double v = world.velocity();
  world.rig.SetPhiObs(at + 0.02);  // 0.06 rad needed at stop_deceleration
  world.w.loop.RunFor(3ms);
  EXPECT_FALSE(world.control.bound_honoured());
  double max_angle = 0.0;
  for (int i = 0; i < 2000; ++i) {
    world.w.loop.RunFor(1ms);
    max_angle = std::max(max_angle, world.angle());
  }
  // Braking at 3 rad/s^2 from (about) where phi_obs appeared, plus the door's lag.
  EXPECT_LT(max_angle, at + v * v / (2.0 * 3.0) + 4e-3 * v + 0.5 * kDeg);
  EXPECT_GT(max_angle, at + 0.02) << "it could not be honoured";
  // An opening does not turn back towards closed: the door holds where it came to rest.
  EXPECT_NEAR(world.angle(), max_angle, 0.5 * kDeg) << "it came back to the bound";
}

TEST(MotionControlComponent, InvalidEstimateBrakesTheDoorWithACommandPerEstimate) {
  World world(0.5);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  world.w.loop.RunFor(300ms);
  world.rig.estimate_valid = false;
  world.w.loop.RunFor(3ms);
  world.rig.commands.clear();
  world.w.loop.RunFor(50ms);
  ASSERT_GE(world.rig.commands.size(), 49u);
  for (const msg::ActuatorCommand& c : world.rig.commands) {
    EXPECT_EQ(c.mode(), msg::ACTUATOR_MODE_BRAKE);
    EXPECT_EQ(c.torque()[0], 0.0);
  }
  world.w.loop.RunFor(500ms);
  EXPECT_EQ(world.velocity(), 0.0) << "held by the brake";
  // Valid again: a new plan from where the door is, no jump toward the old reference.
  world.rig.estimate_valid = true;
  world.w.loop.RunFor(3ms);
  EXPECT_NEAR(world.control.reference().position, world.angle(), 1e-3);
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_TORQUE);
}

TEST(MotionControlComponent, AutoOpenWithEstimatorNoiseStillStopsWithinHalfADegree) {
  // Noise well above the EKF's (potentiometer sigma 0.17 mrad, the velocity a few mrad/s).
  World world(0.35);
  world.rig.position_noise = 5e-4;
  world.rig.velocity_noise = 0.01;
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  double max_angle = 0.0;
  for (int i = 0; i < 3500; ++i) {
    world.w.loop.RunFor(1ms);
    max_angle = std::max(max_angle, world.angle());
  }
  EXPECT_LT(max_angle, 1.0 + 0.5 * kDeg);
  EXPECT_NEAR(world.angle(), 1.0, 0.5 * kDeg);
  EXPECT_TRUE(world.control.faults().empty());
}

TEST(MotionControlComponent, RegularStopStopsAtTheStopDecelerationAndHolds) {
  World world(0.35);
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.2);
  world.w.loop.RunFor(800ms);
  const double at_stop = world.angle();
  const double v = world.velocity();
  ASSERT_GT(v, 0.5);
  world.rig.SetMode(msg::MODE_REGULAR_STOP, msg::LAW_MOTION_CONTROL);
  world.w.loop.RunFor(2s);
  const double braking = v * v / (2.0 * 3.0);  // stop_deceleration
  EXPECT_NEAR(world.angle() - at_stop, braking, 0.5 * kDeg);
  EXPECT_NEAR(world.velocity(), 0.0, 1e-3) << "held at rest";
  ASSERT_FALSE(world.rig.commands.empty());
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_TORQUE) << "holds actively";
}

TEST(MotionControlComponent, EmergencyStopBrakesAClosingDoorWithinTheBangBangDistance) {
  World world(1.1);
  world.rig.SetMode(msg::MODE_AUTO_CLOSE, msg::LAW_MOTION_CONTROL);
  while (world.velocity() > -0.59) world.w.loop.RunFor(1ms);
  const double at_stop = world.angle();
  const double v = -world.velocity();
  world.rig.SetMode(msg::MODE_EMERGENCY_STOP, msg::LAW_EMERGENCY_BRAKE);
  world.rig.commands.clear();
  world.w.loop.RunFor(1s);
  const double analytic = v * v / (2.0 * 50.0 / 14.38);
  // Latency: the mode reaches the component one tick later, its command the plant one more.
  EXPECT_LE(at_stop - world.angle(), analytic + 3 * v * 1e-3 + 1e-3);
  EXPECT_EQ(world.velocity(), 0.0);
  ASSERT_FALSE(world.rig.commands.empty());
  EXPECT_EQ(world.rig.commands.front().mode(), msg::ACTUATOR_MODE_TORQUE);
  EXPECT_EQ(world.rig.commands.front().torque()[0], 50.0) << "full opening torque";
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_BRAKE);
}

// Closes with `mode` from 0.6 rad until the plant's lock catches the door (or 3 s); returns
// the closing speed of the last step before the catch.
double CloseIntoTheLock(World& world, msg::DoorModeState mode) {
  world.rig.SetMode(mode, msg::LAW_MOTION_CONTROL);
  double latch_speed = 0.0;
  for (int i = 0; i < 3000 && !world.rig.door.plant.state().latched; ++i) {
    latch_speed = -world.velocity();
    world.w.loop.RunFor(1ms);
  }
  return latch_speed;
}

// The lock's main-latch window of the simulated door lock (sim/ecus DoorLockParams).
constexpr double kLockSpeedMin = 0.1;  // [rad/s]
constexpr double kLockSpeedMax = 0.6;  // [rad/s]

TEST(MotionControlComponent, AutoCloseDrivesTheDoorThroughTheSealIntoTheLockWindow) {
  World world(0.6);
  const double latch_speed = CloseIntoTheLock(world, msg::MODE_AUTO_CLOSE);
  ASSERT_TRUE(world.rig.door.plant.state().latched) << "the seal stopped the door";
  EXPECT_GE(latch_speed, kLockSpeedMin);
  EXPECT_LE(latch_speed, kLockSpeedMax);
  world.w.loop.RunFor(100ms);
  const msg::ActuatorCommand& last = world.rig.commands.back();
  EXPECT_EQ(last.mode(), msg::ACTUATOR_MODE_DISABLED) << "left to the lock";
  EXPECT_EQ(last.torque()[0], 0.0);
  EXPECT_TRUE(world.control.faults().empty());
}

TEST(MotionControlComponent, PushCloseIsSlowButSpeedsUpForTheLock) {
  World world(0.6);
  world.rig.SetMode(msg::MODE_AUTO_PUSH_CLOSE, msg::LAW_MOTION_CONTROL);
  double fastest_reference = 0.0;
  double fastest_door = 0.0;
  while (world.angle() > 0.15) {  // the speed-up starts 0.08 rad above the latch
    world.w.loop.RunFor(1ms);
    fastest_reference = std::max(fastest_reference, -world.control.reference().velocity);
    fastest_door = std::max(fastest_door, -world.velocity());
  }
  EXPECT_NEAR(fastest_reference, 0.3, 1e-9) << "push_speed";
  EXPECT_LT(fastest_door, 0.3 + 0.05) << "the detent moves the door a little off the reference";
  const double latch_speed = CloseIntoTheLock(world, msg::MODE_AUTO_PUSH_CLOSE);
  ASSERT_TRUE(world.rig.door.plant.state().latched);
  EXPECT_GE(latch_speed, kLockSpeedMin);
  EXPECT_LE(latch_speed, kLockSpeedMax);
}

TEST(MotionControlComponent, ADoorBouncingOffTheSealIsNoTrackingFault) {
  // Too slow for the seal: the door bounces back while the reference goes on to the latch.
  World world(0.6, {{"closing_speed", "0.3"}});
  CloseIntoTheLock(world, msg::MODE_AUTO_CLOSE);
  EXPECT_FALSE(world.rig.door.plant.state().latched);
  EXPECT_TRUE(world.control.faults().empty());
  EXPECT_LT(world.angle(), 0.03) << "pressed into the seal";
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_TORQUE);
}

TEST(MotionControlComponent, PreLatchAtTheSealIsReachedAtTheClosingSpeed) {
  // A lock that catches at the pre-latch inside the seal; the component is told its angle.
  sim::SwingDoorParams door = testing::LoadDoorParams();
  door.latch.angle = 0.012;
  World world(0.6, {{"latch_angle", "0.012"}}, door);
  const double latch_speed = CloseIntoTheLock(world, msg::MODE_AUTO_CLOSE);
  ASSERT_TRUE(world.rig.door.plant.state().latched);
  EXPECT_NEAR(latch_speed, 0.5, 0.05);
  world.w.loop.RunFor(10ms);
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_DISABLED);
}

TEST(MotionControlComponent, BlockedDoorTripsTheMonitorReportsAFaultAndDisablesUntilRearmed) {
  World world(0.35);
  world.rig.wall = 0.6;
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  world.w.loop.RunFor(2s);
  ASSERT_TRUE(world.control.tracking_tripped());
  const std::vector<runtime::Fault> faults = world.control.faults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].code, MotionControl::kFaultTrackingError);
  // The reference runs on at 0.6 rad/s for the 100 ms: 0.05 + 0.06 rad when it trips.
  EXPECT_NE(faults[0].message.find("tracking error 0.11"), std::string::npos) << faults[0].message;
  EXPECT_NE(faults[0].message.find("for 101 ms"), std::string::npos) << faults[0].message;
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_DISABLED);
  EXPECT_LT(world.angle(), 0.62);

  // Still AUTO_OPEN (the state machine has not reacted): stays disabled.
  world.w.loop.RunFor(500ms);
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_DISABLED);
  // The state machine takes the door into its safe state: the fault clears (so it can
  // reset), and after READY a new AUTO_OPEN drives again.
  world.rig.SetMode(msg::MODE_SAFE_STATE, msg::LAW_NONE);
  world.w.loop.RunFor(100ms);
  EXPECT_TRUE(world.control.faults().empty());
  EXPECT_FALSE(world.control.tracking_tripped());
  world.rig.SetMode(msg::MODE_READY, msg::LAW_IMPEDANCE_CONTROL);
  world.w.loop.RunFor(100ms);
  world.rig.wall = -1.0;
  world.rig.SetMode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL, 1.0);
  world.w.loop.RunFor(3s);
  EXPECT_EQ(world.rig.commands.back().mode(), msg::ACTUATOR_MODE_TORQUE);
  EXPECT_NEAR(world.angle(), 1.0, 0.5 * kDeg);
}

}  // namespace
}  // namespace activedoor::motion_control
