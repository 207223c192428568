// door.impedance_control in lock-step: a feeder publishes the estimate, mode, collision state,
// sensor frame and user commands; a recorder reads actuator_command.
#include "activedoor/impedance_control/impedance_control_component.h"

#include <gtest/gtest.h>

#include <vector>

#include "activedoor/impedance_control/register.h"
#include "test_components.h"

namespace activedoor::impedance_control {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

class Feeder final : public runtime::Component {
 public:
  explicit Feeder(runtime::ComponentContext c) : Component(std::move(c)) {}
  double position = 0.5;
  double velocity = 0.0;
  bool valid = true;
  msg::ControlLaw law = msg::LAW_IMPEDANCE_CONTROL;
  double obstacle = 1.2;
  std::optional<msg::UserCommand> command;  // sent once at the next tick
  int estimates = 0;

 private:
  void Tick() {
    msg::DoorMode mode;
    mode.state(law == msg::LAW_IMPEDANCE_CONTROL ? msg::MODE_HAND_MODE : msg::MODE_AUTO_OPEN);
    mode.active_law(law);
    (void)mode_.Publish(mode);
    msg::CollisionState collision;
    collision.max_collision_free_position({obstacle});
    (void)collision_.Publish(collision);
    if (command) {
      (void)commands_.Publish(*command);
      command.reset();
    }
    msg::DoorEstimate e;
    e.position({position});
    e.velocity({velocity});
    e.acceleration({0.0});
    e.external_torque({0.0});
    e.valid(valid);
    position += velocity * 1e-3;
    (void)estimate_.Publish(e);
    ++estimates;
  }
  runtime::Output<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Output<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Output<msg::UserCommand> commands_{*this, "user_command", "command"};
  runtime::Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

class Recorder final : public runtime::Component {
 public:
  explicit Recorder(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::vector<msg::ActuatorCommand> commands;

 private:
  runtime::Input<msg::ActuatorCommand> in_{
      *this, "actuator_command", "control",
      [this](const msg::ActuatorCommand& c) { commands.push_back(c); }};
};

struct World {
  LockstepWorld w;
  ImpedanceControlComponent& control;
  Feeder& feeder;
  Recorder& recorder;
  explicit World(const runtime::ParameterMap& params = {})
      : control(w.Add<ImpedanceControlComponent>("impedance", params)),
        feeder(w.Add<Feeder>("feeder")),
        recorder(w.Add<Recorder>("recorder")) {}
};

TEST(ImpedanceControlComponent, IsRegisteredAndDeclaresItsPorts) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("door.impedance_control"), nullptr);
  World world;
  std::vector<std::string> topics;
  for (const auto* port : world.control.ports()) topics.push_back(port->declared_topic());
  for (const char* t : {"door_estimate", "door_mode", "user_command", "collision_state",
                        "sensor_frame", "actuator_command"}) {
    EXPECT_NE(std::find(topics.begin(), topics.end(), t), topics.end()) << t;
  }
}

TEST(ImpedanceControlComponent, OneCommandPerEstimateOnlyWhileItsLawIsActive) {
  World world;
  world.feeder.law = msg::LAW_MOTION_CONTROL;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(100ms);
  EXPECT_TRUE(world.recorder.commands.empty()) << "motion control's law: silent";
  world.feeder.law = msg::LAW_IMPEDANCE_CONTROL;
  world.w.loop.RunFor(2ms);  // the mode arrives before the estimate of the same tick
  const int before = world.feeder.estimates;
  const std::size_t commands_before = world.recorder.commands.size();
  world.w.loop.RunFor(100ms);
  EXPECT_EQ(world.recorder.commands.size() - commands_before,
            static_cast<std::size_t>(world.feeder.estimates - before));
  ASSERT_FALSE(world.recorder.commands.empty());
  const msg::ActuatorCommand& c = world.recorder.commands.back();
  EXPECT_EQ(c.source(), msg::COMMAND_SOURCE_IMPEDANCE_CONTROL);
  EXPECT_EQ(c.mode(), msg::ACTUATOR_MODE_TORQUE);
  ASSERT_EQ(c.torque().size(), 1u);
  ASSERT_EQ(c.torque_limit().size(), 1u);
  EXPECT_EQ(c.torque_limit()[0], 50.0);
  EXPECT_GT(c.input_stamp_ns(), 0u);
  EXPECT_LE(c.input_stamp_ns(), c.header().stamp_ns());
  world.feeder.law = msg::LAW_NONE;
  world.w.loop.RunFor(5ms);
  const std::size_t at_stop = world.recorder.commands.size();
  world.w.loop.RunFor(50ms);
  EXPECT_EQ(world.recorder.commands.size(), at_stop) << "SAFE_STATE: silent";
}

TEST(ImpedanceControlComponent, InvalidEstimateGivesABrakeCommand) {
  World world;
  world.feeder.valid = false;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(20ms);
  ASSERT_FALSE(world.recorder.commands.empty());
  EXPECT_EQ(world.recorder.commands.back().mode(), msg::ACTUATOR_MODE_BRAKE);
  EXPECT_EQ(world.recorder.commands.back().torque()[0], 0.0);
}

TEST(ImpedanceControlComponent, DoorStopBrakesAFastDoorNearTheReportedObstacle) {
  World world;
  world.feeder.position = 0.5;
  world.feeder.velocity = 1.5;
  world.feeder.obstacle = 0.7;  // curve speed at 0.5: sqrt(2 1.75 0.17) = 0.77 rad/s
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(5ms);
  ASSERT_FALSE(world.recorder.commands.empty());
  EXPECT_DOUBLE_EQ(world.recorder.commands.back().torque()[0], -50.0);
  EXPECT_LT(world.control.last_output().impedance.stop, -50.0);
}

TEST(ImpedanceControlComponent, UserCommandSwitchesTheProfileByNameOrFullValues) {
  World world(runtime::ParameterMap{{"profile", "light"}});
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(5ms);
  EXPECT_EQ(world.control.controller()->profile().name, "light");
  msg::UserCommand by_name;
  by_name.profile().name("heavy");
  world.feeder.command = by_name;
  world.w.loop.RunFor(5ms);
  EXPECT_EQ(world.control.controller()->profile().relative_mass, 1.4);
  msg::UserCommand unknown;
  unknown.profile().name("turbo");
  world.feeder.command = unknown;
  world.w.loop.RunFor(5ms);
  EXPECT_EQ(world.control.controller()->profile().name, "heavy") << "unknown name: kept";
  msg::UserCommand full;
  full.profile().name("mine");
  full.profile().relative_mass(0.8);
  full.profile().damping(3.0);
  full.profile().door_notch(false);
  full.profile().max_deceleration(1.2);
  full.profile().stop_damping(100.0);
  full.profile().release_time(1.0);
  full.profile().max_opening(0.9);
  world.feeder.command = full;
  world.w.loop.RunFor(5ms);
  const UserProfile& p = world.control.controller()->profile();
  EXPECT_EQ(p.name, "mine");
  EXPECT_EQ(p.relative_mass, 0.8);
  EXPECT_EQ(p.damping, 3.0);
  EXPECT_FALSE(p.door_notch);
  EXPECT_EQ(p.max_opening, 0.9);
  msg::UserCommand keep;  // all zero: keep
  world.feeder.command = keep;
  world.w.loop.RunFor(5ms);
  EXPECT_EQ(world.control.controller()->profile().name, "mine");
}

TEST(ImpedanceControlComponent, BadParametersAreConfigureErrorsNamingThem) {
  for (auto [key, value] :
       {std::pair{"scheme", "admittance"}, {"profile", "turbo"}, {"lock_speed_min", "0.9"}}) {
    LockstepWorld w;
    auto c = std::make_unique<ImpedanceControlComponent>(
        w.executor.MakeContext("impedance", "front_left", {}, 1));
    runtime::Status s = w.executor.Add(std::move(c), {{key, value}});
    ASSERT_FALSE(s) << key;
    EXPECT_NE(s.message().find(key == std::string("lock_speed_min") ? "lock_speed_max" : key),
              std::string::npos)
        << s.message();
  }
}

TEST(ImpedanceControlComponent, SchemeParameterSelectsTheScheme) {
  World world(runtime::ParameterMap{{"scheme", "position_based_force_observer"}});
  EXPECT_EQ(world.control.controller()->scheme(), Scheme::kPositionBasedForceObserver);
  World default_world;
  EXPECT_EQ(default_world.control.controller()->scheme(), Scheme::kForceFeedbackPd);
}

}  // namespace
}  // namespace activedoor::impedance_control
