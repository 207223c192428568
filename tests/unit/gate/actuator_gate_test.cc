// ActuatorGate on its own: the allowed-modes parameter, and the three stages in order — a
// fresh command of the selected law passes, a lost door mode latches the safe state (no
// torque, lock request NONE, actuator state FAULT) until a door mode without a law clears it.
#include "activedoor/gate/actuator_gate.h"

#include <gtest/gtest.h>

namespace activedoor::gate {
namespace {

constexpr std::int64_t kMs = 1'000'000;

ActuatorGate MakeGate() {
  ActuatorGateConfig config;
  config.gate.allowed_modes = *ParseAllowedModes("AUTO_OPEN");
  config.gate.rate_limit = 1e9;  // 1e6 Nm per ms: no ramp after the first cycle
  auto gate = ActuatorGate::Create(config);
  EXPECT_TRUE(gate) << gate.message();
  return *gate;
}

msg::DoorMode Mode(msg::DoorModeState state, msg::ControlLaw law) {
  msg::DoorMode m;
  m.state(state);
  m.active_law(law);
  m.lock_request(msg::LOCK_REQUEST_RELEASE);
  return m;
}

msg::ActuatorCommand Torque(double torque) {
  msg::ActuatorCommand c;
  c.mode(msg::ACTUATOR_MODE_TORQUE);
  c.source(msg::COMMAND_SOURCE_MOTION_CONTROL);
  c.torque({torque});
  return c;
}

TEST(ParseAllowedModes, UnknownModeIsAnErrorNamingParameterAndToken) {
  auto mask = ParseAllowedModes("READY, AUTO_OPEN");
  ASSERT_TRUE(mask);
  EXPECT_EQ(*mask, (1u << msg::MODE_READY) | (1u << msg::MODE_AUTO_OPEN));
  auto bad = ParseAllowedModes("READY,OPEN");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("allowed_modes: unknown door mode 'OPEN'"), std::string::npos)
      << bad.message();
}

TEST(ActuatorGate, FreshCommandOfTheSelectedLawPassesInAnAllowedMode) {
  ActuatorGate gate = MakeGate();
  const msg::DoorMode mode = Mode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL);
  gate.Store(Torque(5.0), 0);
  // The first cycle has no time step for the rate limit (torque 0); the second passes.
  (void)gate.Step({.now_ns = 0, .door_mode = &mode, .sensors_valid = true});
  const auto out = gate.Step(
      {.now_ns = 1 * kMs, .door_mode = &mode, .door_mode_received_ns = 0, .sensors_valid = true});
  EXPECT_EQ(out.drives.reason, GateReason::kPassed);
  EXPECT_EQ(out.drives.torque[0], 5.0);
  EXPECT_EQ(out.state, msg::ACTUATOR_STATE_ACTIVE);
  EXPECT_FALSE(out.source_lost);
  EXPECT_EQ(gate.LockRequest(&mode), msg::LOCK_REQUEST_RELEASE);
}

TEST(ActuatorGate, LostDoorModeLatchesTheSafeStateUntilAModeWithoutALaw) {
  ActuatorGate gate = MakeGate();
  const msg::DoorMode open = Mode(msg::MODE_AUTO_OPEN, msg::LAW_MOTION_CONTROL);
  // The door mode arrived at 0 and never again; the default timeout is 300 ms.
  gate.Store(Torque(5.0), 400 * kMs);
  auto out = gate.Step(
      {.now_ns = 401 * kMs, .door_mode = &open, .door_mode_received_ns = 0, .sensors_valid = true});
  EXPECT_EQ(out.drives.reason, GateReason::kBlockedStale) << "latched: the gate sees no command";
  EXPECT_EQ(out.state, msg::ACTUATOR_STATE_FAULT);
  ASSERT_TRUE(out.source_lost);
  EXPECT_NE(out.source_lost->find("no door_mode for 300 ms (last AUTO_OPEN)"), std::string::npos)
      << *out.source_lost;
  EXPECT_EQ(gate.LockRequest(&open), msg::LOCK_REQUEST_NONE);

  // A fresh door mode that still selects the law: commands must stay fresh for the recovery
  // time (20 ms) first; one cycle later the latch holds.
  gate.Store(Torque(5.0), 402 * kMs);
  out = gate.Step({.now_ns = 402 * kMs,
                   .door_mode = &open,
                   .door_mode_received_ns = 402 * kMs,
                   .sensors_valid = true});
  EXPECT_TRUE(gate.latched());
  // SAFE_STATE (no law) clears it at once.
  const msg::DoorMode safe = Mode(msg::MODE_SAFE_STATE, msg::LAW_NONE);
  out = gate.Step({.now_ns = 403 * kMs,
                   .door_mode = &safe,
                   .door_mode_received_ns = 403 * kMs,
                   .sensors_valid = true});
  EXPECT_FALSE(gate.latched());
  EXPECT_FALSE(out.source_lost);
  EXPECT_EQ(out.drives.reason, GateReason::kBlockedMode) << "SAFE_STATE never energises";
}

}  // namespace
}  // namespace activedoor::gate
