// door.state_machine in lock-step: a feeder publishes door estimates and sensor frames at 1 kHz
// and user commands on demand, peers named like the hal report faults on component_health, a
// probe records door_mode. Proves the wiring: requests reach the mode and the law, faults of
// watched components and a silent estimate reach SAFE_STATE at once, the heartbeat repeats.
#include "activedoor/state_machine/door_state_machine_component.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "activedoor/state_machine/register.h"
#include "test_components.h"

namespace activedoor::state_machine {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

constexpr std::uint32_t Bit(msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); }

class Feeder final : public runtime::Component {
 public:
  explicit Feeder(runtime::ComponentContext c) : Component(std::move(c)) {}
  bool sending = true;
  bool valid = true;
  double position = 0.5;
  bool touch = false;
  bool touch_valid = true;
  msg::LatchState latch = msg::LATCH_OPEN;
  std::optional<msg::UserCommand> command;     // published at the next tick
  std::optional<msg::ClampingLevel> clamping;  // published every tick while set

 private:
  void Tick() {
    if (command) {
      (void)command_.Publish(*command);
      command.reset();
    }
    if (clamping) {
      msg::ClampingWarning w;
      w.level(*clamping);
      (void)clamping_.Publish(w);
    }
    if (!sending) return;
    msg::SensorFrame f;
    f.touch(touch);
    f.latch_state(latch);
    f.valid_mask((touch_valid ? Bit(msg::SENSOR_TOUCH) : 0u) | Bit(msg::SENSOR_LATCH));
    (void)frame_.Publish(f);
    msg::DoorEstimate e;
    e.position({position});
    e.velocity({0.0});
    e.valid(valid);
    (void)estimate_.Publish(e);
  }
  runtime::Output<msg::SensorFrame> frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
  runtime::Output<msg::UserCommand> command_{*this, "user_command", "command"};
  runtime::Output<msg::ClampingWarning> clamping_{*this, "clamping_warning", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

// Any component that reports a fault on its health from its own tick, as the hal would.
class Peer final : public runtime::Component {
 public:
  explicit Peer(runtime::ComponentContext c) : Component(std::move(c)) {}
  bool faulty = false;
  std::uint32_t code = 7;
  std::optional<runtime::Time> reported_at;

 private:
  void Tick() {
    if (faulty && !reported_at) {
      ReportFault(code, "drive ECU silent");
      reported_at = Now();
    } else if (!faulty && reported_at) {
      ClearFault(code);
      reported_at.reset();
    }
  }
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::vector<msg::DoorMode> modes;
  const msg::DoorMode& last() const { return modes.back(); }

 private:
  runtime::Input<msg::DoorMode> in_{*this, "door_mode", "state",
                                    [this](const msg::DoorMode& m) { modes.push_back(m); }};
};

struct World {
  LockstepWorld w;
  Feeder& feeder;
  Peer& hal;
  Peer& radio;
  DoorStateMachineComponent& machine;
  Probe& probe;

  explicit World(runtime::ParameterMap params = {})
      : feeder(w.Add<Feeder>("feeder")),
        hal(w.Add<Peer>("hal")),
        radio(w.Add<Peer>("radio")),
        machine(w.Add<DoorStateMachineComponent>("state_machine", params)),
        probe(w.Add<Probe>("probe")) {
    EXPECT_TRUE(w.executor.ActivateAll());
  }
  void Run(runtime::Duration d) { w.loop.RunFor(d); }
  msg::DoorModeState Mode() const {
    return probe.modes.empty() ? msg::MODE_SAFE_STATE : probe.last().state();
  }
  // Runs until `state` is published; returns the time it took, or nullopt.
  std::optional<runtime::Duration> RunUntil(msg::DoorModeState state, runtime::Duration timeout) {
    const runtime::Time start = w.loop.clock().Now();
    while (w.loop.clock().Now() - start < timeout) {
      w.loop.RunFor(100us);
      if (!probe.modes.empty() && probe.last().state() == state) {
        return runtime::Time(static_cast<std::int64_t>(probe.last().header().stamp_ns())) - start;
      }
    }
    return std::nullopt;
  }
  void Command(msg::UserRequest request, bool active = true) {
    msg::UserCommand c;
    c.request(request);
    c.active(active);
    feeder.command = c;
  }
};

TEST(DoorStateMachineComponent, IsRegisteredAndDeclaresItsPorts) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("door.state_machine"), nullptr);
  World world;
  std::vector<std::string> topics;
  for (const auto* p : world.machine.ports()) topics.push_back(p->declared_topic());
  EXPECT_EQ(topics, (std::vector<std::string>{"door_estimate", "user_command", "sensor_frame",
                                              "clamping_warning", "collision_state",
                                              "component_health", "door_mode"}));
  EXPECT_EQ(world.machine.fault_sources(),
            (std::vector<std::string>{"hal", "estimator", "state_estimation", "motion_control"}));
}

TEST(DoorStateMachineComponent, LeavesSafeStateOnceEstimatesComeThenAutoOpenSelectsMotionControl) {
  World world;
  world.Run(1ms);
  ASSERT_FALSE(world.probe.modes.empty());
  EXPECT_EQ(world.probe.modes.front().state(), msg::MODE_SAFE_STATE);
  EXPECT_EQ(world.probe.modes.front().active_law(), msg::LAW_NONE);
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  EXPECT_EQ(world.probe.last().active_law(), msg::LAW_IMPEDANCE_CONTROL);
  EXPECT_EQ(world.probe.last().last_transition().signal(), msg::SIGNAL_RESET);

  world.Command(msg::REQUEST_AUTO_OPEN);
  const auto took = world.RunUntil(msg::MODE_AUTO_OPEN, 10ms);
  ASSERT_TRUE(took);
  EXPECT_LE(*took, 2ms) << "the command is published at the next 1 ms tick, evaluated at the "
                           "estimate after it";
  const msg::DoorMode& m = world.probe.last();
  EXPECT_EQ(m.active_law(), msg::LAW_MOTION_CONTROL);
  EXPECT_EQ(m.target_position(), std::vector<double>{1.2});
  EXPECT_EQ(m.lock_request(), msg::LOCK_REQUEST_NONE);
  EXPECT_EQ(m.last_transition().from_state(), msg::MODE_READY);
  EXPECT_EQ(m.last_transition().to_state(), msg::MODE_AUTO_OPEN);
  EXPECT_EQ(m.last_transition().signal(), msg::SIGNAL_AO);
  EXPECT_EQ(m.last_transition().stamp_ns(), m.header().stamp_ns());
  EXPECT_EQ(m.header().door(), "front_left");
}

TEST(DoorStateMachineComponent, AStopRequestDuringAnOpeningIsRecordedAsSignalStop) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.Command(msg::REQUEST_AUTO_OPEN);
  ASSERT_TRUE(world.RunUntil(msg::MODE_AUTO_OPEN, 10ms));
  world.Command(msg::REQUEST_STOP);
  ASSERT_TRUE(world.RunUntil(msg::MODE_REGULAR_STOP, 10ms));
  EXPECT_EQ(world.probe.last().last_transition().signal(), msg::SIGNAL_STOP);
}

TEST(DoorStateMachineComponent, EveryActivationStartsInSafeState) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.machine.Deactivate();
  world.Run(10ms);
  ASSERT_TRUE(world.machine.Activate());
  world.Run(1ms);
  EXPECT_EQ(world.Mode(), msg::MODE_SAFE_STATE);
  EXPECT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
}

TEST(DoorStateMachineComponent, AHalFaultIsSafeStateWithinOneEstimateCycle) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.hal.faulty = true;
  ASSERT_TRUE(world.RunUntil(msg::MODE_SAFE_STATE, 10ms));
  ASSERT_TRUE(world.hal.reported_at);
  const runtime::Time safe_at(static_cast<std::int64_t>(world.probe.last().header().stamp_ns()));
  EXPECT_LE(safe_at - *world.hal.reported_at, 1ms);
  EXPECT_EQ(world.probe.last().active_law(), msg::LAW_NONE);
  EXPECT_EQ(world.probe.last().last_transition().signal(), msg::SIGNAL_FAULT);

  world.Run(500ms);
  EXPECT_EQ(world.Mode(), msg::MODE_SAFE_STATE) << "stays while the fault lasts";
  world.hal.faulty = false;
  // The safe state latches for recovery_time (0.5 s) of clean inputs after the fault is gone.
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 600ms)) << "the fault cleared: automatic reset";
}

// A loaded host: every 150 ms the estimate stalls for 25 ms, past its 20 ms deadline. Each stall
// is a FAULT; the 125 ms of clean estimates between two stalls are shorter than recovery_time
// (0.5 s), so the door enters SAFE_STATE once and stays there instead of flapping to READY and
// back after every stall. Once the stalls stop, it resets recovery_time after the last one.
TEST(DoorStateMachineComponent, RepeatedEstimateStallsLatchTheSafeStateInsteadOfFlapping) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  const std::size_t first = world.probe.modes.size() - 1;  // the READY sample
  for (int stall = 0; stall < 10; ++stall) {
    world.feeder.sending = false;
    world.Run(25ms);
    world.feeder.sending = true;
    world.Run(125ms);
  }
  int entries = 0;
  int recoveries = 0;
  for (std::size_t i = first + 1; i < world.probe.modes.size(); ++i) {
    const auto before = world.probe.modes[i - 1].state();
    const auto now = world.probe.modes[i].state();
    entries += before != msg::MODE_SAFE_STATE && now == msg::MODE_SAFE_STATE;
    recoveries += before == msg::MODE_SAFE_STATE && now != msg::MODE_SAFE_STATE;
  }
  EXPECT_EQ(entries, 1) << "the first stall";
  EXPECT_EQ(recoveries, 0) << "1.5 s of stalls: SAFE_STATE latched throughout";
  EXPECT_EQ(world.Mode(), msg::MODE_SAFE_STATE);
  EXPECT_EQ(world.probe.last().safe_state_entries(), 1u);
  EXPECT_EQ(world.probe.last().safe_state_recoveries(), 0u);
  const auto faults = world.machine.faults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].code, DoorStateMachineComponent::kFaultSafeStateLatched);
  EXPECT_NE(faults[0].message.find("SAFE_STATE latched (entry 1, 0 recoveries)"), std::string::npos)
      << faults[0].message;

  // The last stall ended 125 ms ago; the reset comes 0.5 s after it (+1 ms estimate period).
  const auto took = world.RunUntil(msg::MODE_READY, 500ms);
  ASSERT_TRUE(took);
  EXPECT_NEAR(std::chrono::duration<double>(*took).count(), 0.5 - 0.125, 0.002);
  EXPECT_EQ(world.probe.last().safe_state_entries(), 1u);
  EXPECT_EQ(world.probe.last().safe_state_recoveries(), 1u);
  const std::vector<runtime::EventCount> health = world.machine.event_counts();
  ASSERT_EQ(health.size(), 2u) << "the counts on component_health";
  EXPECT_EQ(health[0].name, "safe_state_entries");
  EXPECT_EQ(health[0].count, 1u);
  EXPECT_EQ(health[1].name, "safe_state_recoveries");
  EXPECT_EQ(health[1].count, 1u);
  EXPECT_TRUE(world.machine.faults().empty()) << "the latch's fault clears with the reset";
}

TEST(DoorStateMachineComponent, ARecoveryTimeNotLongerThanOneStalePeriodIsAConfigureError) {
  LockstepWorld w;
  auto c = std::make_unique<DoorStateMachineComponent>(
      w.executor.MakeContext("state_machine", "front_left", {}, 1));
  const runtime::Status s =
      w.executor.Add(std::move(c), {{"recovery_time", "0.2"}, {"estimate_timeout", "0.2"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("recovery_time"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("estimate_timeout"), std::string::npos) << s.message();
}

TEST(DoorStateMachineComponent, AFaultOfAComponentNotWatchedIsIgnored) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.radio.faulty = true;
  world.Run(200ms);
  EXPECT_EQ(world.Mode(), msg::MODE_READY);
}

TEST(DoorStateMachineComponent, AToleratedDegradationOfTheHalIsNoFault) {
  World world;
  EXPECT_EQ(world.machine.tolerated_faults(),
            (std::vector<DoorStateMachineComponent::ToleratedFault>{
                {"hal", 2}, {"hal", 9}, {"hal", 10}, {"hal", 11}, {"hal", 12}}));
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.hal.code = 10;  // the buttons' frame is lost: the hal releases held buttons itself
  world.hal.faulty = true;
  world.Run(200ms);
  ASSERT_TRUE(world.hal.reported_at);
  EXPECT_EQ(world.Mode(), msg::MODE_READY);
}

TEST(DoorStateMachineComponent, AMalformedToleratedFaultIsAConfigureErrorNamingTheEntry) {
  for (const char* bad : {"hal", "hal:", ":3", "hal:x", "hal:3x"}) {
    LockstepWorld w;
    auto c = std::make_unique<DoorStateMachineComponent>(
        w.executor.MakeContext("state_machine", "front_left", {}, 1));
    const runtime::Status s = w.executor.Add(std::move(c), {{"tolerated_faults", bad}});
    ASSERT_FALSE(s) << bad;
    EXPECT_NE(s.message().find("tolerated_faults"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(bad), std::string::npos) << s.message();
  }
}

TEST(DoorStateMachineComponent, ASilentEstimateIsSafeStateWithinTheDeadline) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.feeder.sending = false;
  const auto took = world.RunUntil(msg::MODE_SAFE_STATE, 200ms);
  ASSERT_TRUE(took);
  EXPECT_LE(*took, 21ms) << "the control QoS deadline is 20 ms";
}

TEST(DoorStateMachineComponent, AnInvalidEstimateIsSafeStateAtTheNextEstimate) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.feeder.valid = false;
  const auto took = world.RunUntil(msg::MODE_SAFE_STATE, 10ms);
  ASSERT_TRUE(took);
  EXPECT_LE(*took, 1ms);
}

TEST(DoorStateMachineComponent, PublishesEveryHundredMillisecondsWithoutAChange) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  const std::size_t before = world.probe.modes.size();
  world.Run(1000ms);
  const std::size_t heartbeats = world.probe.modes.size() - before;
  EXPECT_GE(heartbeats, 9u);
  EXPECT_LE(heartbeats, 11u) << "one per 100 ms, not one per estimate";
  EXPECT_EQ(world.probe.last().last_transition().to_state(), msg::MODE_READY);
}

TEST(DoorStateMachineComponent, ClampingWhileClosingStopsTheDoorThroughTheTopic) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.Command(msg::REQUEST_AUTO_CLOSE);
  ASSERT_TRUE(world.RunUntil(msg::MODE_AUTO_CLOSE, 10ms));
  EXPECT_EQ(world.probe.last().target_position(), std::vector<double>{0.0});
  world.feeder.clamping = msg::CLAMP_LEVEL_WARNING;
  ASSERT_TRUE(world.RunUntil(msg::MODE_REGULAR_STOP, 10ms));
  EXPECT_EQ(world.probe.last().last_transition().signal(), msg::SIGNAL_EMERGENCY);
  // The feeder's door stands still: the stop finishes and the reversal starts.
  ASSERT_TRUE(world.RunUntil(msg::MODE_AUTO_OPEN, 500ms));
  EXPECT_EQ(world.probe.last().target_position(), std::vector<double>{0.5 + 0.2});
}

TEST(DoorStateMachineComponent, AnOpeningFromTheLatchRequestsTheRelease) {
  World world;
  world.feeder.position = 0.0;
  world.feeder.latch = msg::LATCH_MAIN_LATCH;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.Command(msg::REQUEST_AUTO_OPEN);
  ASSERT_TRUE(world.RunUntil(msg::MODE_AUTO_OPEN, 10ms));
  EXPECT_EQ(world.probe.last().lock_request(), msg::LOCK_REQUEST_RELEASE);
  EXPECT_EQ(world.probe.last().target_position(), std::vector<double>{0.0}) << "held";
  world.feeder.latch = msg::LATCH_OPEN;
  world.Run(3ms);
  EXPECT_EQ(world.probe.last().lock_request(), msg::LOCK_REQUEST_NONE);
  EXPECT_EQ(world.probe.last().target_position(), std::vector<double>{1.2});
}

TEST(DoorStateMachineComponent, ATouchWithoutItsValidBitIsNotATouch) {
  World world;
  ASSERT_TRUE(world.RunUntil(msg::MODE_READY, 300ms));
  world.feeder.touch = true;
  world.feeder.touch_valid = false;
  world.Run(50ms);
  EXPECT_EQ(world.Mode(), msg::MODE_READY);
  world.feeder.touch_valid = true;
  EXPECT_TRUE(world.RunUntil(msg::MODE_HAND_MODE, 5ms));
}

TEST(DoorStateMachineComponent, FaultSourcesMatchInstanceNamesAndTheirLastSegment) {
  const std::vector<std::string> sources{"hal", "estimator"};
  EXPECT_TRUE(DoorStateMachineComponent::IsFaultSource("hal", sources));
  EXPECT_TRUE(DoorStateMachineComponent::IsFaultSource("control_ecu/hal", sources));
  EXPECT_TRUE(DoorStateMachineComponent::IsFaultSource("front_left.estimator", sources));
  EXPECT_FALSE(DoorStateMachineComponent::IsFaultSource("hal2", sources));
  EXPECT_FALSE(DoorStateMachineComponent::IsFaultSource("radio", sources));
  EXPECT_FALSE(DoorStateMachineComponent::IsFaultSource("", sources));
}

TEST(DoorStateMachineComponent, AListOfSourcesIsTrimmedAndAnEmptyOneIsAConfigureError) {
  {
    World world(runtime::ParameterMap{{"fault_sources", " hal , motion_control ,"}});
    EXPECT_EQ(world.machine.fault_sources(), (std::vector<std::string>{"hal", "motion_control"}));
  }
  LockstepWorld w;
  auto c = std::make_unique<DoorStateMachineComponent>(
      w.executor.MakeContext("state_machine", "front_left", {}, 1));
  const runtime::Status s = w.executor.Add(std::move(c), {{"fault_sources", " , "}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("fault_sources"), std::string::npos) << s.message();
}

TEST(DoorStateMachineComponent, AStallTimeShorterThanTheDwellIsAConfigureErrorNamingBoth) {
  LockstepWorld w;
  auto c = std::make_unique<DoorStateMachineComponent>(
      w.executor.MakeContext("state_machine", "front_left", {}, 1));
  const runtime::Status s =
      w.executor.Add(std::move(c), {{"stall_time", "0.1"}, {"standstill_dwell", "0.2"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("stall_time"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("standstill_dwell"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace activedoor::state_machine
