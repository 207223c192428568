// door.state_estimation in lock-step: a source publishes 1 kHz sensor frames of a door turning
// at a constant 0.5 rad/s (as the hal would: potentiometer, encoder count, accelerometer,
// inclination) and an actuator status; a probe records the door estimates.
#include "activedoor/state_estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "activedoor/state_estimation/register.h"
#include "test_components.h"

namespace activedoor::state_estimation {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

constexpr double kStartAngle = 0.4;  // [rad]
constexpr double kSpeed = 0.5;       // [rad/s]

std::uint32_t Bit(msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); }

class FrameSource final : public runtime::Component {
 public:
  explicit FrameSource(runtime::ComponentContext c) : Component(std::move(c)) {}
  bool publishing = true;
  bool potentiometer_valid = true;
  bool status_publishing = true;
  double speed = kSpeed;        // [rad/s] of the door
  int inclination_from = 1;     // the first frame whose inclination bit is set
  double applied_torque = 0.0;  // [N m] reported in actuator_status
  door_model::Inclination inclination{.pitch = 0.0, .roll = 5.0 * std::numbers::pi / 180.0};
  int frames = 0;
  std::uint64_t last_stamp_ns = 0;

  double TrueAngle() const { return kStartAngle + speed * 1e-3 * frames; }

 private:
  void Tick() {
    if (!publishing) return;
    ++frames;
    const door_model::SwingDoorModel model;
    const double phi = TrueAngle();
    msg::SensorFrame f;
    f.joint_angle({phi});
    const double step = 2.0 * std::numbers::pi / (480.0 * 100.0);
    f.encoder_count({static_cast<std::int32_t>(std::floor(phi / step))});
    f.acceleration({model.AccelerometerReading(phi, 0.0, inclination)});
    f.inclination({inclination.pitch, inclination.roll});
    std::uint32_t mask = Bit(msg::SENSOR_ENCODER) | Bit(msg::SENSOR_ACCELEROMETER);
    if (frames >= inclination_from) mask |= Bit(msg::SENSOR_INCLINATION);
    if (potentiometer_valid) mask |= Bit(msg::SENSOR_POTENTIOMETER);
    f.valid_mask(mask);
    (void)frames_.Publish(f);
    last_stamp_ns = f.header().stamp_ns();
    if (!status_publishing) return;
    msg::ActuatorStatus status;
    status.applied_torque({applied_torque});
    (void)status_.Publish(status);
  }
  runtime::Output<msg::SensorFrame> frames_{*this, "sensor_frame", "control"};
  runtime::Output<msg::ActuatorStatus> status_{*this, "actuator_status", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

class EstimateProbe final : public runtime::Component {
 public:
  explicit EstimateProbe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::vector<msg::DoorEstimate> received;

 private:
  runtime::Input<msg::DoorEstimate> in_{
      *this, "door_estimate", "control",
      [this](const msg::DoorEstimate& e) { received.push_back(e); }};
};

bool HasFault(const StateEstimator& e, std::uint32_t code) {
  for (const auto& f : e.faults()) {
    if (f.code == code) return true;
  }
  return false;
}

struct World {
  LockstepWorld w;
  FrameSource& source;
  StateEstimator& estimator;
  EstimateProbe& probe;
  explicit World(const runtime::ParameterMap& params = {},
                 runtime::QosTable qos = runtime::QosTable::Defaults())
      : w(std::move(qos)),
        source(w.Add<FrameSource>("source")),
        estimator(w.Add<StateEstimator>("estimator", params)),
        probe(w.Add<EstimateProbe>("probe")) {}
};

TEST(StateEstimator, IsRegisteredAndDeclaresItsTopics) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("door.state_estimation"), nullptr);
  World world;
  std::vector<std::string> topics;
  for (const auto* port : world.estimator.ports()) {
    topics.push_back(port->declared_topic() + (port->is_input() ? " in" : " out"));
  }
  EXPECT_EQ(topics, (std::vector<std::string>{"sensor_frame in", "actuator_status in",
                                              "door_estimate out"}));
}

TEST(StateEstimator, PublishesOneEstimatePerFrameValidOnceConverged) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(300ms);
  const auto& got = world.probe.received;
  ASSERT_EQ(static_cast<int>(got.size()), world.source.frames);
  EXPECT_FALSE(got.front().valid()) << "just initialised: velocity still unknown";
  const msg::DoorEstimate& last = got.back();
  EXPECT_TRUE(last.valid());
  EXPECT_EQ(last.header().door(), "front_left");
  EXPECT_EQ(last.header().stamp_ns(), world.source.last_stamp_ns);
  ASSERT_EQ(last.position().size(), 1u);
  const double step = 2.0 * std::numbers::pi / 48000.0;
  EXPECT_NEAR(last.position()[0], world.source.TrueAngle(), step);
  EXPECT_NEAR(last.velocity()[0], kSpeed, 0.005);
  EXPECT_NEAR(last.acceleration()[0], 0.0, 0.05);
  ASSERT_EQ(last.covariance().size(), 9u);
  Eigen::Matrix3d p;
  for (int i = 0; i < 9; ++i) p(i / 3, i % 3) = last.covariance()[static_cast<std::size_t>(i)];
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues().minCoeff(), 0.0);
  EXPECT_NEAR(last.inclination()[1], 5.0 * std::numbers::pi / 180.0, 1e-9);
  // At constant speed nothing but gravity and friction act: tau_ext = -tau_G + tau_F.
  const door_model::SwingDoorModel model;
  const double expected =
      -model.GravityTorque(world.source.TrueAngle(),
                           {.pitch = 0.0, .roll = 5.0 * std::numbers::pi / 180.0}) +
      4.0;
  EXPECT_NEAR(last.external_torque()[0], expected, 0.5);
  EXPECT_TRUE(world.estimator.faults().empty());
}

TEST(StateEstimator, AppliedActuatorTorqueIsNotSeenAsExternal) {
  World quiet;
  World driven;
  driven.source.applied_torque = 25.0;
  ASSERT_TRUE(quiet.w.executor.ActivateAll());
  ASSERT_TRUE(driven.w.executor.ActivateAll());
  quiet.w.loop.RunFor(200ms);
  driven.w.loop.RunFor(200ms);
  // Same motion with 25 N m from the drive: the observer attributes 25 N m less to the user.
  EXPECT_NEAR(quiet.probe.received.back().external_torque()[0] -
                  driven.probe.received.back().external_torque()[0],
              25.0, 0.1);
  // The hal stops reporting: after actuator_status_timeout (20 ms) the drive has switched off,
  // so no torque is applied any more.
  driven.source.status_publishing = false;
  quiet.w.loop.RunFor(100ms);  // 20 ms until stale, then 8 time constants of the low-pass
  driven.w.loop.RunFor(100ms);
  EXPECT_NEAR(quiet.probe.received.back().external_torque()[0],
              driven.probe.received.back().external_torque()[0], 0.1);
}

// At start-up the hal releases the inclination only with the fourth slow frame (10 Hz, E2E),
// ~0.3 s after the fast frames. A door standing at 0.4 rad on a car rolled by 10 deg feels
// tau_G = 23 N m of gravity; an estimate whose inclination is level would put it at -4.5 N m
// (the hinge axis is tilted), and a law holding the door with that would let it fall open. So:
// no estimate is valid before its gravity model is known, the first one comes from the standing
// door's accelerometer (after 40 ms settling + 20 ms average, i.e. before the state machine's
// 100 ms reset), and from then on its gravity torque at the door's angle is right to the
// accelerometer's resolution (0.01 m/s^2 -> 0.17 N m; 0.5 N m allowed) and the observer,
// started with it, attributes to the outside only what holds the door against gravity.
TEST(StateEstimator, StartsWithTheStandingDoorsGravityBeforeTheFirstInclinationReading) {
  World world;
  world.source.speed = 0.0;
  world.source.applied_torque = 0.0;  // braked: the brake, outside the model, holds the door
  world.source.inclination = {.pitch = 0.0, .roll = 10.0 * std::numbers::pi / 180.0};
  world.source.inclination_from = 300;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(400ms);
  const door_model::SwingDoorModel model;
  const double gravity = model.GravityTorque(kStartAngle, world.source.inclination);
  ASSERT_GT(gravity, 15.0) << "the scene must have a gravity torque worth holding";
  int first_valid = -1;
  for (std::size_t i = 0; i < world.probe.received.size(); ++i) {
    const msg::DoorEstimate& e = world.probe.received[i];
    if (!e.valid()) continue;
    if (first_valid < 0) first_valid = static_cast<int>(i) + 1;
    const door_model::Inclination used{.pitch = e.inclination()[0], .roll = e.inclination()[1]};
    ASSERT_NEAR(model.GravityTorque(e.position()[0], used), gravity, 0.5) << "frame " << i + 1;
    ASSERT_NEAR(e.external_torque()[0], -gravity, 0.5) << "frame " << i + 1;
  }
  ASSERT_GT(first_valid, 0) << "never valid";
  EXPECT_GE(first_valid, 60) << "valid before the accelerometer could have settled";
  EXPECT_LE(first_valid, 80) << "the start-up gravity must not wait for the inclination sensor";
  EXPECT_NEAR(world.probe.received.back().inclination()[1], 10.0 * std::numbers::pi / 180.0, 1e-9)
      << "the sensor's reading replaces the start-up fit";
}

// A door that moves gives no start-up gravity: the estimate stays invalid until the sensor's
// reading comes, rather than guess.
TEST(StateEstimator, MovingDoorWaitsForTheInclinationReading) {
  World world;
  world.source.inclination_from = 200;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(199ms);
  for (const msg::DoorEstimate& e : world.probe.received) ASSERT_FALSE(e.valid());
  world.w.loop.RunFor(2ms);
  EXPECT_TRUE(world.probe.received.back().valid());
}

TEST(StateEstimator, FramesThatStopGiveAFaultAndAnInvalidEstimateThenRecover) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(100ms);
  ASSERT_TRUE(world.probe.received.back().valid());
  world.source.publishing = false;
  const std::size_t before = world.probe.received.size();
  world.w.loop.RunFor(30ms);  // the control QoS deadline is 20 ms
  EXPECT_TRUE(HasFault(world.estimator, StateEstimator::kFaultSensorSilent));
  ASSERT_GT(world.probe.received.size(), before);
  EXPECT_FALSE(world.probe.received.back().valid());
  EXPECT_FALSE(world.estimator.filter()->initialised()) << "reset after the silence";
  // Still silent: the invalid estimate keeps coming once per deadline period, the fault stays.
  const std::size_t during = world.probe.received.size();
  world.w.loop.RunFor(50ms);
  EXPECT_GE(world.probe.received.size(), during + 2);
  EXPECT_FALSE(world.probe.received.back().valid());
  EXPECT_EQ(world.estimator.faults().size(), 1u);

  world.source.publishing = true;
  world.w.loop.RunFor(100ms);
  EXPECT_FALSE(HasFault(world.estimator, StateEstimator::kFaultSensorSilent));
  EXPECT_TRUE(world.probe.received.back().valid());
}

TEST(StateEstimator, LostSensorFrameWriterIsAFault) {
  // Without a deadline only the writer's liveliness (50 ms lease here) tells it is gone.
  runtime::QosTable qos = runtime::QosTable::Defaults();
  qos.Set({"control", runtime::Reliability::kBestEffort, runtime::Durability::kVolatile, 1,
           runtime::Duration{0}, std::chrono::milliseconds(50)});
  World world({}, qos);
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(100ms);
  ASSERT_TRUE(world.probe.received.back().valid());
  world.w.transport.Silence("test_ecu/source");
  world.w.loop.RunFor(40ms);
  EXPECT_FALSE(HasFault(world.estimator, StateEstimator::kFaultSensorSilent)) << "lease not over";
  world.w.loop.RunFor(20ms);
  EXPECT_TRUE(HasFault(world.estimator, StateEstimator::kFaultSensorSilent));
  EXPECT_FALSE(world.probe.received.back().valid());
}

TEST(StateEstimator, PotentiometerInvalidForLongerThanItsTimeoutIsAFault) {
  World world(runtime::ParameterMap{{"potentiometer_timeout", "0.01"}});
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(100ms);
  world.source.potentiometer_valid = false;
  world.w.loop.RunFor(5ms);
  EXPECT_FALSE(HasFault(world.estimator, StateEstimator::kFaultPotentiometerLost));
  EXPECT_TRUE(world.probe.received.back().valid()) << "a few frames are bridged";
  world.w.loop.RunFor(10ms);
  EXPECT_TRUE(HasFault(world.estimator, StateEstimator::kFaultPotentiometerLost));
  EXPECT_FALSE(world.probe.received.back().valid());
  world.source.potentiometer_valid = true;
  world.w.loop.RunFor(5ms);
  EXPECT_FALSE(HasFault(world.estimator, StateEstimator::kFaultPotentiometerLost));
  EXPECT_TRUE(world.probe.received.back().valid());
}

TEST(StateEstimator, OutOfRangeParameterIsAConfigureErrorNamingIt) {
  LockstepWorld w;
  auto c =
      std::make_unique<StateEstimator>(w.executor.MakeContext("estimator", "front_left", {}, 1));
  const runtime::Status s = w.executor.Add(std::move(c), {{"accelerometer_bandwidth", "-5"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("accelerometer_bandwidth"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace activedoor::state_estimation
