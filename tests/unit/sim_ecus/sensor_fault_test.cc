// A sensor node that falls silent or sends bad CRCs, with the real hal and the simulated door
// in lock-step on one in-process CAN bus: the hal must command zero torque with the brake and
// report the fault on component_health within 2 control cycles (1 ms each) of the first frame
// that is missing or corrupt. The count is printed as a figure.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/health.h"
#include "activedoor/sim/ecus/door_ecus.h"
#include "test_components.h"

namespace activedoor::sim::ecus {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::HalDriver;
using activedoor::testing::LockstepWorld;

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::ActuatorStatus> status;
  std::optional<msg::ComponentHealth> hal_health;

 private:
  runtime::Input<msg::ActuatorStatus> status_{*this, "actuator_status", "control",
                                              [this](const msg::ActuatorStatus& s) { status = s; }};
  runtime::Input<msg::ComponentHealth> health_{*this, "component_health", "diagnostics",
                                               [this](const msg::ComponentHealth& h) {
                                                 if (h.component_name() == "hal") hal_health = h;
                                               }};
};

bool HasSensorFastFault(const std::optional<msg::ComponentHealth>& h) {
  if (!h) return false;
  for (const auto& f : h->faults()) {
    if (f.code() == hal::DoorHal::kFaultSensorFast) return true;
  }
  return false;
}

struct World {
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"sensor_fault_test", bus};
  LockstepWorld w;
  DoorEcus& ecus;
  hal::DoorHal& hal;
  HalDriver& controller;
  Probe& probe;

  World()
      : ecus(w.Add<DoorEcus>("ecus", {{"can_interface", "inproc:sensor_fault_test"}})),
        hal(w.Add<hal::DoorHal>(
            "hal", {{"can_interface", "inproc:sensor_fault_test"}, {"rate_limit", "100000"}})),
        controller(w.Add<HalDriver>("controller")),
        probe(w.Add<Probe>("probe")) {
    controller.torque = 20.0;  // motion control opening in AUTO_OPEN
  }

  bool Energised() const {
    return probe.status && probe.status->gate_decision() == msg::GATE_PASSED &&
           probe.status->applied_torque()[0] == 20.0;
  }
  bool SafeState() const {
    return probe.status && probe.status->gate_decision() == msg::GATE_BLOCKED_E2E &&
           probe.status->applied_torque()[0] == 0.0 &&
           probe.status->state() == msg::ACTUATOR_STATE_FAULT;
  }

  // Injects `fault` and runs 1 ms cycles until the hal blocks with the fault on
  // component_health (at most `limit`). The ECUs step before the hal in every tick (added
  // first), so cycle 1 is the hal's first cycle without the frame the node failed to send.
  std::optional<int> CyclesToSafeState(SensorNodeFault fault, int limit = 20) {
    ecus.SetSensorNodeFault(fault);
    for (int cycle = 1; cycle <= limit; ++cycle) {
      w.loop.RunFor(1ms);
      if (SafeState() && HasSensorFastFault(probe.hal_health)) return cycle;
    }
    return std::nullopt;
  }
};

constexpr int kMaxCycles = 2;  // the requirement: safe state within 2 control cycles

TEST(SensorNodeFault, ParsesItsParameterNames) {
  EXPECT_EQ(ParseSensorNodeFault("silent"), SensorNodeFault::kSilent);
  EXPECT_EQ(ParseSensorNodeFault("bad_crc"), SensorNodeFault::kBadCrc);
  EXPECT_EQ(ParseSensorNodeFault("none"), SensorNodeFault::kNone);
  EXPECT_FALSE(ParseSensorNodeFault("loud"));
}

TEST(SensorNodeFault, SilentSensorNodeGivesSafeStateAndFaultWithinTwoCycles) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(50ms);
  ASSERT_TRUE(world.Energised()) << "the door must be driven before the fault";
  ASSERT_FALSE(HasSensorFastFault(world.probe.hal_health));

  const auto cycles = world.CyclesToSafeState(SensorNodeFault::kSilent);
  ASSERT_TRUE(cycles) << "no safe state within 20 cycles";
  std::printf("silent sensor node: safe state + fault after %d control cycle(s)\n", *cycles);
  EXPECT_LE(*cycles, kMaxCycles);
  // The drive obeys the hal's blocked command in the next step: output stage off, brake on.
  world.w.loop.RunFor(1ms);
  EXPECT_FALSE(world.ecus.simulator()->drive().enabled);
  EXPECT_FALSE(world.ecus.simulator()->drive().brake_released);
  EXPECT_EQ(world.ecus.simulator()->drive().torque, 0.0);
}

TEST(SensorNodeFault, BadCrcGivesSafeStateAndAnE2eFaultWithinTwoCycles) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(50ms);
  ASSERT_TRUE(world.Energised());

  const auto cycles = world.CyclesToSafeState(SensorNodeFault::kBadCrc);
  ASSERT_TRUE(cycles) << "no safe state within 20 cycles";
  std::printf("bad-CRC sensor node: safe state + fault after %d control cycle(s)\n", *cycles);
  EXPECT_LE(*cycles, kMaxCycles);
  bool names_e2e = false;
  for (const auto& f : world.probe.hal_health->faults()) {
    names_e2e =
        names_e2e || f.message().to_string().find("INVALID after ERROR") != std::string::npos;
  }
  EXPECT_TRUE(names_e2e) << "the fault names the E2E state and the CRC error class";
}

TEST(SensorNodeFault, OneLostFrameIsToleratedAndTheDoorStaysDriven) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(50ms);
  ASSERT_TRUE(world.Energised());
  world.ecus.SetSensorNodeFault(SensorNodeFault::kSilent);
  world.w.loop.RunFor(1ms);  // exactly one DoorSensor_Fast frame lost
  world.ecus.SetSensorNodeFault(SensorNodeFault::kNone);
  for (int i = 0; i < 20; ++i) {
    world.w.loop.RunFor(1ms);
    EXPECT_TRUE(world.Energised()) << "cycle " << i;
  }
  EXPECT_FALSE(HasSensorFastFault(world.probe.hal_health));
}

TEST(SensorNodeFault, SensorNodeComingBackClearsTheFaultAndReenergises) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(50ms);
  ASSERT_TRUE(world.CyclesToSafeState(SensorNodeFault::kSilent));
  world.ecus.SetSensorNodeFault(SensorNodeFault::kNone);
  world.w.loop.RunFor(20ms);  // E2E INVALID -> VALID after 6 good frames
  EXPECT_TRUE(world.Energised());
  EXPECT_FALSE(HasSensorFastFault(world.probe.hal_health));
}

TEST(SensorNodeFault, ParameterSilencesTheNodeFromTheStart) {
  LockstepWorld w;
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"sensor_fault_param", bus};
  auto& ecus = w.Add<DoorEcus>(
      "ecus", {{"can_interface", "inproc:sensor_fault_param"}, {"sensor_node_fault", "silent"}});
  ASSERT_NE(ecus.simulator(), nullptr);
  EXPECT_EQ(ecus.simulator()->sensor_node_fault(), SensorNodeFault::kSilent);
  auto bad = std::make_unique<DoorEcus>(w.executor.MakeContext("bad", "front_left", {}, 1));
  runtime::Status s = w.executor.Add(
      std::move(bad), {{"can_interface", "inproc:sensor_fault_param"}, {"sensor_node_fault", "x"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("sensor_node_fault"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace activedoor::sim::ecus
