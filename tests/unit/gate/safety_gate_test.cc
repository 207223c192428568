// The safety gate: one test per rule; each fails when its rule is removed from Step().
#include "activedoor/gate/safety_gate.h"

#include <gtest/gtest.h>

#include <vector>

namespace activedoor::gate {
namespace {

constexpr std::uint32_t kAllowedMode = 1;  // e.g. AUTO_OPEN
constexpr std::uint32_t kBlockedMode = 9;  // e.g. SAFE_STATE
constexpr std::int64_t kMs = 1'000'000;

SafetyGateConfig Config() {
  return {.joints = 2,
          .torque_limit = 20.0,
          .rate_limit = 10'000.0,
          .command_timeout_ns = 10 * kMs,
          .allowed_modes = 1u << kAllowedMode};
}

// A command that passes every rule: fresh, allowed mode, sensors valid, small torque.
struct Request {
  std::vector<double> torque{1.0, -1.0};
  std::vector<double> limit{};
  GateInput input;
  Request() {
    input.mode = RequestedMode::kTorque;
    input.command_age_ns = 1 * kMs;
    input.door_mode = kAllowedMode;
    input.have_door_mode = true;
    input.sensors_valid = true;
  }
  GateInput& at(std::int64_t now) {
    input.now_ns = now;
    input.torque = torque;
    input.torque_limit = limit;
    return input;
  }
};

// Steps the gate once at 1 ms so the rate limit (10 Nm per ms here) is not what stops it.
GateOutput Warm(SafetyGate& gate, Request& r) {
  gate.Step(r.at(0));
  return gate.Step(r.at(1 * kMs));
}

void ExpectSafe(const GateOutput& out) {
  EXPECT_FALSE(out.enable);
  EXPECT_FALSE(out.brake_release);
  for (double t : out.torque) EXPECT_EQ(t, 0.0);
}

TEST(SafetyGate, FreshCommandInAnAllowedModePassesUnchanged) {
  SafetyGate gate(Config());
  Request r;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kPassed);
  EXPECT_TRUE(out.enable);
  EXPECT_TRUE(out.brake_release);
  EXPECT_DOUBLE_EQ(out.torque[0], 1.0);
  EXPECT_DOUBLE_EQ(out.torque[1], -1.0);
}

TEST(SafetyGate, ModeThatDoesNotAllowEnergisingGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.door_mode = kBlockedMode;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedMode);
  ExpectSafe(out);
}

TEST(SafetyGate, CommandFromASourceTheLawDoesNotSelectGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.source_selected = false;  // allowed mode, but the other controller's command
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedMode);
  ExpectSafe(out);
}

TEST(SafetyGate, NoDoorModeYetGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.have_door_mode = false;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedMode);
  ExpectSafe(out);
}

TEST(SafetyGate, TorqueAboveTheLimitIsSaturated) {
  SafetyGate gate(Config());
  Request r;
  r.torque = {35.0, -35.0};
  gate.Step(r.at(0));
  const GateOutput out = gate.Step(r.at(10 * kMs));  // 100 Nm of rate budget
  EXPECT_EQ(out.reason, GateReason::kSaturated);
  EXPECT_DOUBLE_EQ(out.torque[0], 20.0);
  EXPECT_DOUBLE_EQ(out.torque[1], -20.0);
}

TEST(SafetyGate, RequestedLimitBelowTheParameterIsHonoured) {
  SafetyGate gate(Config());
  Request r;
  r.torque = {15.0, 15.0};
  r.limit = {5.0, 0.0};  // joint 2: no requested limit
  gate.Step(r.at(0));
  const GateOutput out = gate.Step(r.at(10 * kMs));
  EXPECT_DOUBLE_EQ(out.torque[0], 5.0);
  EXPECT_DOUBLE_EQ(out.torque[1], 15.0);
}

TEST(SafetyGate, TorqueStepIsRateLimited) {
  SafetyGateConfig c = Config();
  c.rate_limit = 1000.0;  // 1 Nm per ms
  SafetyGate gate(c);
  Request r;
  r.torque = {10.0, -10.0};
  gate.Step(r.at(0));
  const GateOutput out = gate.Step(r.at(1 * kMs));
  EXPECT_EQ(out.reason, GateReason::kRateLimited);
  EXPECT_NEAR(out.torque[0], 1.0, 1e-12);
  EXPECT_NEAR(out.torque[1], -1.0, 1e-12);
  const GateOutput next = gate.Step(r.at(2 * kMs));
  EXPECT_NEAR(next.torque[0], 2.0, 1e-12);
}

TEST(SafetyGate, CommandOlderThanTheTimeoutGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  Warm(gate, r);
  r.input.command_age_ns = 10 * kMs;  // at the timeout: still fresh
  EXPECT_EQ(gate.Step(r.at(2 * kMs)).reason, GateReason::kPassed);
  r.input.command_age_ns = 10 * kMs + 1;
  const GateOutput out = gate.Step(r.at(3 * kMs));
  EXPECT_EQ(out.reason, GateReason::kBlockedStale);
  ExpectSafe(out);
}

TEST(SafetyGate, NoCommandYetGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.command_age_ns.reset();
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedStale);
  ExpectSafe(out);
}

TEST(SafetyGate, InvalidSensorDataGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.sensors_valid = false;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedSensor);
  ExpectSafe(out);
}

TEST(SafetyGate, DriveFaultGivesZeroTorqueAndBrake) {
  SafetyGate gate(Config());
  Request r;
  r.input.drive_fault = true;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBlockedFault);
  ExpectSafe(out);
}

TEST(SafetyGate, BlockIsImmediateAndNotSlowedByTheRateLimit) {
  SafetyGateConfig c = Config();
  c.rate_limit = 1000.0;
  SafetyGate gate(c);
  Request r;
  r.torque = {10.0, 10.0};
  for (int i = 0; i <= 20; ++i) gate.Step(r.at(i * kMs));
  ASSERT_DOUBLE_EQ(gate.last_torque()[0], 10.0);
  r.input.sensors_valid = false;
  ExpectSafe(gate.Step(r.at(21 * kMs)));
  // and the next pass ramps up from zero again
  r.input.sensors_valid = true;
  EXPECT_NEAR(gate.Step(r.at(22 * kMs)).torque[0], 1.0, 1e-12);
}

TEST(SafetyGate, BrakeRequestGivesZeroTorqueWithBrakeEngaged) {
  SafetyGate gate(Config());
  Request r;
  r.input.mode = RequestedMode::kBrake;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kBrake);
  ExpectSafe(out);
}

TEST(SafetyGate, DisabledRequestGivesZeroTorqueWithBrakeReleased) {
  SafetyGate gate(Config());
  Request r;
  r.input.mode = RequestedMode::kDisabled;
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.reason, GateReason::kDisabled);
  EXPECT_FALSE(out.enable);
  EXPECT_TRUE(out.brake_release);
  EXPECT_EQ(out.torque[0], 0.0);
}

TEST(SafetyGate, NonFiniteTorqueIsSentAsZero) {
  SafetyGate gate(Config());
  Request r;
  r.torque = {std::numeric_limits<double>::quiet_NaN(), 1.0};
  const GateOutput out = Warm(gate, r);
  EXPECT_EQ(out.torque[0], 0.0);
}

TEST(SafetyGate, JointsBeyondTheConfiguredOnesGetZero) {
  SafetyGateConfig c = Config();
  c.joints = 1;
  SafetyGate gate(c);
  Request r;
  const GateOutput out = Warm(gate, r);
  EXPECT_DOUBLE_EQ(out.torque[0], 1.0);
  EXPECT_EQ(out.torque[1], 0.0);
}

TEST(SafetyGate, InvalidConfigIsAnErrorNamingTheField) {
  SafetyGateConfig c = Config();
  c.torque_limit = 0.0;
  auto gate = SafetyGate::Create(c);
  ASSERT_FALSE(gate);
  EXPECT_NE(gate.message().find("torque_limit"), std::string::npos) << gate.message();
  c = Config();
  c.command_timeout_ns = 0;
  EXPECT_FALSE(SafetyGate::Create(c));
  c = Config();
  c.rate_limit = -1.0;
  EXPECT_FALSE(SafetyGate::Create(c));
  c = Config();
  c.joints = 0;
  EXPECT_FALSE(SafetyGate::Create(c));
}

}  // namespace
}  // namespace activedoor::gate
