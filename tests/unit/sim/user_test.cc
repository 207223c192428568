// Simulated user: scripted profiles and the virtual hand's human limits (thesis 4.2.1.1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/user/scripted_user.h"
#include "activedoor/sim/user/virtual_hand.h"
#include "sim_test_support.h"

namespace activedoor::sim {
namespace {

TEST(ForceProfileTest, InterpolatesBetweenKeysAndIsZeroOutside) {
  auto p = ForceProfile::Create({{0.0, 0.0}, {0.1, 60.0}, {0.3, 60.0}, {0.4, 0.0}});
  ASSERT_TRUE(p) << p.message();
  EXPECT_DOUBLE_EQ(p->At(0.05), 30.0);
  EXPECT_DOUBLE_EQ(p->At(0.2), 60.0);
  EXPECT_DOUBLE_EQ(p->At(-0.1), 0.0);
  EXPECT_DOUBLE_EQ(p->At(0.5), 0.0);
}

TEST(ForceProfileTest, ForceAboveNinetyNewtonsIsRejectedNamingTheKey) {
  auto p = ForceProfile::Create({{0.0, 0.0}, {0.1, 120.0}});
  ASSERT_FALSE(p);
  EXPECT_NE(p.message().find("key 1 (t = 0.1 s, F = 120 N)"), std::string::npos) << p.message();
}

TEST(ScriptedUserTest, InnerHandleGivesSevenTenthsOfTheForceAsTorque) {
  ScriptedUser user;
  user.Add({1.0, 0.7, *ForceProfile::Create({{0.0, 50.0}, {1.0, 50.0}})});
  EXPECT_DOUBLE_EQ(user.Torque(1.5), 35.0);
  EXPECT_DOUBLE_EQ(user.Torque(0.5), 0.0);
  EXPECT_TRUE(user.InContact(1.5));
  EXPECT_FALSE(user.InContact(2.5));
}

TEST(VirtualHandTest, LimitsBeyondTheThesisFiguresAreRejected) {
  EXPECT_FALSE(VirtualHand::Create({.bandwidth = 20.0}));
  EXPECT_FALSE(VirtualHand::Create({.max_force = 120.0}));
  EXPECT_TRUE(VirtualHand::Create({}));
}

TEST(VirtualHandTest, PushForceRisesWithTheHandsTimeConstant) {
  auto hand = VirtualHand::Create({.bandwidth = 5.0});
  ASSERT_TRUE(hand);
  hand->Push(-80.0, -1.0);  // release angle never reached
  // First order at 5 Hz: tau = 1 / (2 pi 5) = 31.8 ms; after 32 steps of 1 ms
  // F = -80 (1 - exp(-32e-3 / tau)) exactly (the filter is discretised exactly).
  const double tau = 1.0 / (2.0 * std::numbers::pi * 5.0);
  HandOutput out;
  double largest_step = 0.0;
  double previous = 0.0;
  for (int i = 0; i < 32; ++i) {
    out = hand->Update(1e-3, 0.5, 0.0);
    largest_step = std::max(largest_step, std::abs(out.force - previous));
    previous = out.force;
  }
  EXPECT_NEAR(out.force, -80.0 * (1.0 - std::exp(-32e-3 / tau)), 1e-9);
  // No step: per ms at most (1 - e^(-1 ms / tau)) of the 80 N gap.
  EXPECT_LE(largest_step, 80.0 * (1.0 - std::exp(-1e-3 / tau)) + 1e-12);
}

TEST(VirtualHandTest, HandGuidesTheDoorToARestPositionAndLetsGo) {
  auto plant = SwingDoorPlant::Create(test::VerticalHingeDoor());
  ASSERT_TRUE(plant);
  plant->Reset({0.3, 0.0, false});
  auto hand = VirtualHand::Create({});
  ASSERT_TRUE(hand);
  hand->MoveTo(0.72);  // rest position 2
  double max_force = 0.0;
  for (int i = 0; i < 5000 && hand->mode() != VirtualHand::Mode::kIdle; ++i) {
    const HandOutput out = hand->Update(1e-3, plant->state().angle, plant->state().velocity);
    max_force = std::max(max_force, std::abs(out.force));
    plant->Step(1e-3, {out.torque, 0.0});
  }
  EXPECT_EQ(hand->mode(), VirtualHand::Mode::kIdle);
  EXPECT_LE(max_force, 90.0);
  for (int i = 0; i < 2000; ++i) plant->Step(1e-3, {});
  // Let go within 0.03 rad of the rest position (the arm spring against 6.5 N m of friction
  // leaves 6.5 / (300 * 1.1^2) = 0.018 rad); the detent holds it within its stick band
  // (6.5 N m / 129 N m/rad = 0.05 rad, see SwingDoorPlantTest).
  EXPECT_NEAR(plant->state().angle, 0.72, 0.05);
  EXPECT_TRUE(plant->sticking());
}

TEST(VirtualHandTest, ClosingPushFromValidationStartLatchesTheDoor) {
  // As SwingDoorPlantTest.ClosingPushFromValidationStartClosesTheDoor, whose energy balance
  // shows 60 N until 0.85 rad suffices; the hand pushes with 80 N, and its 32 ms rise costs
  // less than 80 N * 1.1 m * 0.01 rad = 0.9 J because the door has barely moved by then.
  auto plant = SwingDoorPlant::Create(test::DefaultDoor());
  ASSERT_TRUE(plant);
  plant->Reset({1.087, 0.0, false});
  auto hand = VirtualHand::Create({});
  ASSERT_TRUE(hand);
  hand->Push(-80.0, 0.85);
  for (int i = 0; i < 3000 && !plant->state().latched; ++i) {
    const HandOutput out = hand->Update(1e-3, plant->state().angle, plant->state().velocity);
    plant->Step(1e-3, {out.torque, 0.0});
  }
  EXPECT_TRUE(plant->state().latched);
  EXPECT_EQ(hand->mode(), VirtualHand::Mode::kIdle) << "let go before the impact (4.2.1.2)";
}

}  // namespace
}  // namespace activedoor::sim

namespace activedoor::sim {
namespace {

// A door the hand cannot move (held at 0.3 rad, e.g. by an obstacle or a door stop) keeps it
// guiding forever unless it gives up: the reference reaches 0.6 rad after 0.3 / 1.5 = 0.2 s,
// then the hand waits settle_timeout (4 s) and lets go; its force falls below contact_force
// within a few of its 32 ms time constants.
TEST(VirtualHandTest, GuidingADoorThatSettlesShortOfTheTargetEndsAfterTheTimeOut) {
  auto hand = VirtualHand::Create({});
  ASSERT_TRUE(hand);
  hand->MoveTo(0.6);
  double gave_up_at = -1.0;
  int gave_up = 0;
  for (int i = 1; i <= 6000; ++i) {
    const HandOutput out = hand->Update(1e-3, 0.3, 0.0);
    if (out.gave_up) {
      ++gave_up;
      gave_up_at = i * 1e-3;
    }
  }
  EXPECT_EQ(hand->mode(), VirtualHand::Mode::kIdle) << "the hand must let go";
  EXPECT_EQ(gave_up, 1);
  EXPECT_NEAR(gave_up_at, 0.2 + hand->params().settle_timeout, 2e-3);
}

// The hand acts at the lever its action names: the torque is F r.
TEST(VirtualHandTest, PushAndGuideActAtTheLeverOfTheAction) {
  auto hand = VirtualHand::Create({});
  ASSERT_TRUE(hand);
  ASSERT_TRUE(hand->Push(50.0, 2.0, 0.7));
  HandOutput out;
  for (int i = 0; i < 200; ++i) out = hand->Update(1e-3, 0.5, 0.0);
  EXPECT_GT(out.force, 49.0);
  EXPECT_DOUBLE_EQ(out.torque, 0.7 * out.force);
  ASSERT_TRUE(hand->MoveTo(0.9, 0.9));
  out = hand->Update(1e-3, 0.5, 0.0);
  EXPECT_DOUBLE_EQ(out.torque, 0.9 * out.force);
  EXPECT_FALSE(hand->Push(50.0, 2.0, 0.0)) << "a lever must be > 0";
  EXPECT_EQ(hand->lever(), 0.9) << "a refused push changes nothing";
}

}  // namespace
}  // namespace activedoor::sim
