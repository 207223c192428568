// The contact expectations of the scenario schema: they judge rigid obstacles, so a scene
// without one, or naming a compliant one, is refused with the key and the reason.
#include <gtest/gtest.h>

#include <string>

#include "activedoor/sim/scenarios/scenario_loader.h"

namespace activedoor::sim {
namespace {

runtime::Expected<Scenario> Parse(const std::string& obstacles, const std::string& expect) {
  const std::string yaml = R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml, geometry: door_geometry_bmw6.yaml}
simulation: {duration: 2.0}
obstacles:
)" + obstacles + "expect:\n" +
                           expect;
  return ParseScenario(yaml, "s.yaml", ACTIVEDOOR_SIM_PARAMS_DIR);
}

constexpr const char* kPostAndHand =
    "  - {name: post, type: cylinder, center: [1.7, -1.6, -0.3], radius: 0.08, height: 2}\n"
    "  - {name: hand, type: sphere, center: [2.0, -0.8, 0.4], radius: 0.05, stiffness: 2000}\n";

TEST(ScenarioContactSchema, ImpactSpeedAndContactForceLoad) {
  auto s = Parse(kPostAndHand,
                 "  - {kind: max_impact_speed, value: 0.2}\n"
                 "  - {kind: max_contact_force, value: 500, obstacle: post}\n");
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(s->expectations.size(), 2U);
  EXPECT_EQ(s->expectations[0].kind, ExpectationKind::kMaxImpactSpeed);
  EXPECT_EQ(s->expectations[0].value, 0.2);
  EXPECT_EQ(s->expectations[1].kind, ExpectationKind::kMaxContactForce);
  EXPECT_EQ(s->expectations[1].obstacle, "post");
}

TEST(ScenarioContactSchema, NamingACompliantObstacleIsRefused) {
  auto s = Parse(kPostAndHand, "  - {kind: max_impact_speed, value: 0.2, obstacle: hand}\n");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("expect[0].obstacle: hand: is compliant"), std::string::npos)
      << s.message();
}

TEST(ScenarioContactSchema, ASceneWithoutRigidObstacleIsRefused) {
  const std::string hand_only =
      "  - {name: hand, type: sphere, center: [2.0, -0.8, 0.4], radius: 0.05, stiffness: 2000}\n";
  auto s = Parse(hand_only, "  - {kind: max_contact_force, value: 500}\n");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("expect[0].kind: max_contact_force: needs a rigid obstacle"),
            std::string::npos)
      << s.message();
}

TEST(ScenarioContactSchema, NegativeLimitsAreRefused) {
  auto s = Parse(kPostAndHand, "  - {kind: max_impact_speed, value: -1}\n");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("expect[0].value"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace activedoor::sim
