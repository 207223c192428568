// sim.door_ecus with hal.door_hal in lock-step on one in-process CAN bus: a controller
// publishes actuator_command and door_mode, a probe reads the hal's sensor_frame. Proves the
// simulated door closes the loop through CAN, E2E and the hal's safety gate.
#include "activedoor/sim/ecus/door_ecus.h"

#include <gtest/gtest.h>

#include <optional>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/sim/ecus/register.h"
#include "test_components.h"

namespace activedoor::sim::ecus {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::HalDriver;
using activedoor::testing::LockstepWorld;

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::SensorFrame> frame;

 private:
  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
                                           [this](const msg::SensorFrame& f) { frame = f; }};
};

constexpr std::uint32_t kPotentiometer = 1u << static_cast<unsigned>(msg::SENSOR_POTENTIOMETER);
constexpr double kStart = 0.35;  // [rad]

struct World {
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"sim_ecus_test", bus};
  LockstepWorld w;
  DoorEcus& ecus;
  hal::DoorHal& hal;
  HalDriver& controller;
  Probe& probe;

  explicit World(runtime::ParameterMap ecu_params = {})
      : ecus(w.Add<DoorEcus>("ecus", WithDefaults(std::move(ecu_params)))),
        hal(w.Add<hal::DoorHal>(
            "hal", {{"can_interface", "inproc:sim_ecus_test"}, {"torque_limit", "30"}})),
        controller(w.Add<HalDriver>("controller")),
        probe(w.Add<Probe>("probe")) {}

  static runtime::ParameterMap WithDefaults(runtime::ParameterMap p) {
    p.emplace("can_interface", "inproc:sim_ecus_test");
    p.emplace("initial_angle", "0.35");
    p.emplace("seed", "3");
    return p;
  }

  double Angle() const {
    EXPECT_TRUE(probe.frame);
    EXPECT_TRUE(probe.frame->valid_mask() & kPotentiometer);
    return probe.frame->joint_angle()[0];
  }
};

TEST(DoorEcus, IsRegisteredAndHasNoTopics) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("sim.door_ecus"), nullptr);
  World world;
  EXPECT_TRUE(world.ecus.ports().empty());
  ASSERT_NE(world.ecus.simulator(), nullptr);
}

TEST(DoorEcus, UnknownInProcessBusIsAConfigureErrorNamingIt) {
  LockstepWorld w;
  auto ecus = std::make_unique<DoorEcus>(w.executor.MakeContext("ecus", "front_left", {}, 1));
  runtime::Status s = w.executor.Add(std::move(ecus), {{"can_interface", "inproc:nowhere"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("nowhere"), std::string::npos) << s.message();
}

TEST(DoorEcus, OpeningTorqueThroughTheHalOpensTheSimulatedDoor) {
  World world;
  world.controller.torque = 20.0;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(20ms);
  const double start = world.Angle();
  EXPECT_NEAR(start, kStart, 0.01);
  world.w.loop.RunFor(1s);
  const double end = world.Angle();
  EXPECT_GT(end - start, 5.0 * 3.14159 / 180.0) << "opened by more than 5 deg";
  EXPECT_NEAR(end, world.ecus.simulator()->plant().state().angle, 0.01);
  EXPECT_TRUE(world.ecus.simulator()->drive().enabled);
}

TEST(DoorEcus, SafeStateKeepsTheDoorWhereItIs) {
  World world;
  world.controller.torque = 20.0;
  world.controller.mode = msg::MODE_SAFE_STATE;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(20ms);
  const double start = world.Angle();
  world.w.loop.RunFor(1s);
  EXPECT_NEAR(world.Angle(), start, 0.5 * 3.14159 / 180.0);
  EXPECT_FALSE(world.ecus.simulator()->drive().enabled);
  EXPECT_EQ(world.ecus.simulator()->drive().torque, 0.0);
}

TEST(DoorEcus, LatchedDoorIsMainLatchOnSensorFrameAndReleaseOpensIt) {
  World world(runtime::ParameterMap{{"initially_latched", "true"}});
  world.controller.torque = 0.0;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(200ms);
  ASSERT_TRUE(world.probe.frame);
  EXPECT_EQ(world.probe.frame->latch_state(), msg::LATCH_MAIN_LATCH);
  EXPECT_TRUE(world.ecus.simulator()->plant().state().latched);
  world.controller.lock_request = msg::LOCK_REQUEST_RELEASE;
  world.w.loop.RunFor(20ms);
  EXPECT_EQ(world.probe.frame->latch_state(), msg::LATCH_RELEASING);
  world.w.loop.RunFor(100ms);  // 80 ms release time
  EXPECT_EQ(world.probe.frame->latch_state(), msg::LATCH_OPEN);
  EXPECT_FALSE(world.ecus.simulator()->plant().state().latched);
  EXPECT_GT(world.Angle(), 0.002) << "the seal pushed the door off the latch";
}

TEST(DoorEcus, DoorDrivenShutIsCaughtAndTheHalReportsTheLatch) {
  World world(runtime::ParameterMap{{"initial_angle", "0.2"}});
  world.controller.torque = -12.0;  // closing
  world.controller.mode = msg::MODE_AUTO_CLOSE;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  for (int i = 0; i < 300 && !world.ecus.simulator()->plant().state().latched; ++i) {
    world.w.loop.RunFor(10ms);
  }
  ASSERT_TRUE(world.ecus.simulator()->plant().state().latched);
  ASSERT_TRUE(world.ecus.simulator()->last_latch_speed());
  const double v = *world.ecus.simulator()->last_latch_speed();
  world.w.loop.RunFor(5ms);  // the status goes out at once on the change
  const msg::LatchState expected = v < 0.1 ? msg::LATCH_PRE_LATCH : msg::LATCH_MAIN_LATCH;
  EXPECT_EQ(world.probe.frame->latch_state(), expected) << "caught at " << v << " rad/s";
}

}  // namespace
}  // namespace activedoor::sim::ecus
