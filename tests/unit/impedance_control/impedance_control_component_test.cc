// door.impedance_control in lock-step: a feeder publishes the estimate, mode, collision state,
// sensor frame and user commands; a recorder reads actuator_command.
#include "activedoor/impedance_control/impedance_control_component.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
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
  bool collision_known = true;              // false: the check has no obstacle data
  bool publish_collision = true;
  int collision_lag_ms = 0;  // the check placed the door where it was this long ago
  // Fills zone, distance and nearest points for the door at the angle it was checked at.
  std::function<void(msg::CollisionState&, double)> shape;
  int estimates = 0;

 private:
  void Tick() {
    msg::DoorMode mode;
    mode.state(law == msg::LAW_IMPEDANCE_CONTROL ? msg::MODE_HAND_MODE : msg::MODE_AUTO_OPEN);
    mode.active_law(law);
    (void)mode_.Publish(mode);
    msg::CollisionState collision;
    collision.max_collision_free_position({obstacle});
    collision.obstacles_known(collision_known);  // no obstacle near, data fresh
    collision.minimum_distance(10.0);
    collision.door_estimate_stamp_ns(static_cast<unsigned long long>(Now().count()) -
                                     collision_lag_ms * 1000000ull);
    if (shape) shape(collision, position - velocity * 1e-3 * collision_lag_ms);
    if (publish_collision) (void)collision_.Publish(collision);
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
  for (auto [key, value] : {std::pair{"scheme", "admittance"},
                            {"profile", "turbo"},
                            {"lock_speed_min", "0.9"},
                            {"collision_spring_clearance", "0.01"},
                            {"collision_wall_stiffness", "5"},
                            {"collision_timeout", "nan"}}) {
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

// Without fresh obstacle data the surroundings are unknown, never free: the stop holds phi_obs
// at the door's angle and the rendering damps every motion.
TEST(ImpedanceControlComponent, MissingStaleOrUnknownCollisionStateHoldsTheDoorAgainstOpening) {
  const double v = 0.3;  // [rad/s] opening, far from any obstacle
  World fresh;
  fresh.feeder.velocity = v;
  ASSERT_TRUE(fresh.w.executor.ActivateAll());
  fresh.w.loop.RunFor(20ms);
  EXPECT_EQ(fresh.control.last_output().collision, 0.0);
  EXPECT_GT(fresh.recorder.commands.back().torque()[0], -10.0) << "fresh and free: no brake";

  for (const char* what : {"missing", "stale", "unknown"}) {
    World world;
    world.feeder.velocity = v;
    world.feeder.publish_collision = what != std::string("missing");
    world.feeder.collision_lag_ms = what == std::string("stale") ? 150 : 0;  // > 0.1 s
    world.feeder.collision_known = what != std::string("unknown");
    ASSERT_TRUE(world.w.executor.ActivateAll());
    world.w.loop.RunFor(200ms);  // the stale check's door estimate exists (150 ms before)
    const ControllerOutput& out = world.control.last_output();
    EXPECT_NEAR(out.collision, -CollisionRenderingParams{}.unknown_damping * v, 1e-9) << what;
    EXPECT_EQ(world.control.controller()->impedance().stop().stop_position(),
              world.feeder.position - v * 1e-3 - VariableDoorStopParams{}.margin)
        << what << ": phi_obs is the door's angle";
    EXPECT_LE(world.recorder.commands.back().torque()[0], -45.0) << what;
  }
}

// A check of the door at `phi`: its nearest point, the model's centre of gravity carried to
// phi, faces an obstacle `gap` [m] ahead of the point's opening motion.
void FaceObstacle(msg::CollisionState& c, double phi, double gap, msg::AvoidanceZone zone) {
  const door_model::SwingDoorModelParams m;
  const Eigen::Vector3d axis = (m.hinge_upper - m.hinge_lower).normalized();
  const Eigen::Vector3d door =
      m.hinge_lower + Eigen::AngleAxisd(-phi, axis) * (m.cog - m.hinge_lower);
  const Eigen::Vector3d j = RevolutePointJacobian(m.hinge_lower, axis, door);
  const Eigen::Vector3d obstacle = door + gap * j.normalized();
  msg::Vector3 d, o;
  d.x(door.x()), d.y(door.y()), d.z(door.z());
  o.x(obstacle.x()), o.y(obstacle.y()), o.z(obstacle.z());
  c.nearest_point_door(d);
  c.nearest_point_obstacle(o);
  c.minimum_distance(gap);
  c.zone(zone);
}

double CogLever() {
  const door_model::SwingDoorModelParams m;
  const Eigen::Vector3d axis = (m.hinge_upper - m.hinge_lower).normalized();
  const Eigen::Vector3d r = m.cog - m.hinge_lower;
  return (r - axis.dot(r) * axis).norm();
}

TEST(ImpedanceControlComponent, RendersTheSpringThroughTheHingeJacobianOfTheNearestPoint) {
  const CollisionRenderingParams p;
  const double v = 0.1;       // [rad/s] approaching
  const double depth = 0.02;  // [m] into the spring zone
  for (int lag : {0, 5}) {
    World world;
    world.feeder.velocity = v;
    world.feeder.collision_lag_ms = lag;
    world.feeder.shape = [&](msg::CollisionState& c, double phi) {
      FaceObstacle(c, phi, p.spring_clearance - depth, msg::ZONE_REPULSIVE_SPRING);
    };
    ASSERT_TRUE(world.w.executor.ActivateAll());
    world.w.loop.RunFor(20ms);
    // The gap the check saw, less what the point moved since: lever v lag.
    const double l = CogLever();
    const double into = depth + l * v * 1e-3 * lag;
    const double expected = -(p.spring_stiffness * into + p.zone_damping * l * v) * l;
    EXPECT_NEAR(world.control.last_output().collision, expected, 1e-6 * std::abs(expected))
        << "lag " << lag << " ms";
  }
}

TEST(ImpedanceControlComponent, CollisionRenderingParameterSwitchesTheRenderingOff) {
  World world(runtime::ParameterMap{{"collision_rendering", "false"}});
  world.feeder.velocity = 0.1;
  world.feeder.shape = [](msg::CollisionState& c, double phi) {
    FaceObstacle(c, phi, 0.01, msg::ZONE_STIFF_WALL);
  };
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(20ms);
  EXPECT_EQ(world.control.last_output().collision, 0.0);
}

}  // namespace
}  // namespace activedoor::impedance_control
