// Scenario files: the shipped scenes load, the schema check names file, line, key, value
// and rule, and the scenes are geometrically what they claim.
#include "activedoor/sim/scenarios/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/two_dof_door_plant.h"
#include "activedoor/sim/user/virtual_hand.h"
#include "sim_test_support.h"

namespace activedoor::sim {
namespace {

constexpr const char* kParams = ACTIVEDOOR_SIM_PARAMS_DIR;

runtime::Expected<Scenario> Parse(const std::string& yaml) {
  return ParseScenario(yaml, "s.yaml", kParams);
}

constexpr const char* kMinimal = R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml}
simulation: {duration: 2.0}
)";

TEST(ScenarioLoaderTest, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ACTIVEDOOR_SIM_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    auto s = LoadScenario(entry.path().string(), kParams);
    EXPECT_TRUE(s) << s.message();
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(ScenarioLoaderTest, BenchmarkScenesOfAppendixD2AreAllThere) {
  for (const char* f : {"d2_1_wall.yaml", "d2_2_pillar.yaml", "d2_3_bunch_of_flowers.yaml",
                        "d2_4_parking_lot.yaml", "d2_5_clamped_hand_outside.yaml",
                        "d2_6_clamped_foot_inside.yaml", "tld_s4_four_spheres.yaml"}) {
    auto s = LoadScenario(test::ScenariosPath(f), kParams);
    ASSERT_TRUE(s) << f << ": " << s.message();
    EXPECT_FALSE(s->obstacles.empty()) << f;
    EXPECT_FALSE(s->expectations.empty()) << f;
  }
  auto tld = LoadScenario(test::ScenariosPath("tld_s4_four_spheres.yaml"), kParams);
  ASSERT_TRUE(tld);
  EXPECT_EQ(tld->door.kind, DoorKind::kTwoLink);
  EXPECT_EQ(tld->obstacles.size(), 4u);
  ASSERT_EQ(tld->commands.size(), 1u);
  EXPECT_TRUE(tld->commands[0].has_goal);
}

TEST(ScenarioLoaderTest, MinimalScenarioGetsDefaults) {
  auto s = Parse(kMinimal);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->step, 1e-3);
  EXPECT_EQ(s->seed, 1u);
  EXPECT_TRUE(s->door.actuator_path.empty());
}

TEST(ScenarioLoaderTest, UnknownKeyIsAnErrorWithItsLineAndTheKnownKeys) {
  auto s = Parse(std::string(kMinimal) + "obstacels: []\n");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(),
            "s.yaml:5: obstacels: [0 entries]: unknown key (known: commands, "
            "description, door, expect, faults, name, obstacles, profile, schema, "
            "simulation, source, user, vehicle)");
  auto nested = Parse(std::string(kMinimal) +
                      "obstacles:\n"
                      "  - {name: post, type: sphere, center: [1, -1.5, 0], radius: 0.1, "
                      "colour: red}\n");
  ASSERT_FALSE(nested);
  EXPECT_EQ(nested.message(),
            "s.yaml:6: obstacles.post.colour: red: unknown key (known: center, "
            "height, name, radius, rpy_deg, size, stiffness, type, velocity)");
}

// yaml-cpp keeps one of two equal keys and drops the other without a word: the second
// `simulation` would silently win over (or lose to) the first.
TEST(ScenarioLoaderTest, DuplicateKeyIsRefusedNamingBothLines) {
  auto s = Parse(std::string(kMinimal) + "simulation: {duration: 3.0}\n");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "s.yaml:5: simulation: {...}: duplicate key (first at line 4)");
  auto nested = Parse(std::string(kMinimal) +
                      "obstacles:\n"
                      "  - {name: post, type: sphere, center: [1, -1.5, 0], radius: 0.1,\n"
                      "     radius: 0.2}\n");
  ASSERT_FALSE(nested);
  EXPECT_EQ(nested.message(),
            "s.yaml:7: obstacles.post.radius: 0.2: duplicate key (first at line 6)");
}

TEST(ScenarioLoaderTest, AbsurdValuesAreRefusedWithTheirRangeAndUnit) {
  auto huge = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml}
simulation: {duration: 1e308}
)");
  ASSERT_FALSE(huge);
  EXPECT_EQ(huge.message(), "s.yaml:4: simulation.duration: 1e308: must be in [0.001, 3600] s");
  auto nan = Parse(std::string(kMinimal) +
                   "obstacles:\n"
                   "  - {name: post, type: sphere, center: [.nan, -1.5, 0], radius: 0.1}\n");
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.message(),
            "s.yaml:6: obstacles.post.center[0]: .nan: must be a finite number in [-20, 20] m");
  auto negative = Parse(std::string(kMinimal) +
                        "user:\n"
                        "  - {at: 0.1, action: touch, duration: -1}\n");
  ASSERT_FALSE(negative);
  EXPECT_EQ(negative.message(), "s.yaml:6: user[0].duration: -1: must be in [0, 1000] s");
}

TEST(ScenarioLoaderTest, EmptyFileIsRefusedAtLineOne) {
  auto s = Parse("");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "s.yaml:1: empty file: expected a mapping");
  const std::string path = ::testing::TempDir() + "empty_scenario.yaml";
  std::ofstream(path) << "# a scenario still to be written\n";
  auto file = LoadScenario(path, kParams);
  ASSERT_FALSE(file);
  EXPECT_EQ(file.message(), path + ":1: empty file: expected a mapping");
}

TEST(ScenarioLoaderTest, HugeValueIsShortenedInTheMessage) {
  auto s = Parse("schema: " + std::string(500, 'x') + R"(
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml}
simulation: {duration: 2.0}
)");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(),
            "s.yaml:1: schema: " + std::string(37, 'x') + "...: expected 'activedoor.scenario/1'");
}

TEST(ScenarioLoaderTest, AllProblemsAreReportedAtOnce) {
  auto s = Parse(std::string(kMinimal) + R"(obstacles:
  - {name: post, type: cylinder, center: [1, -1.5, 0], radius: -0.1, height: 2}
commands:
  - {at: 0.5, signal: OPEN}
user:
  - {at: 0.1, action: push, force: -120, release_angle: 0.8}
)");
  ASSERT_FALSE(s);
  EXPECT_EQ(
      s.message(),
      "s.yaml:6: obstacles.post.radius: -0.1: must be in [0.001, 10] m\n"
      "s.yaml:10: user[0].force: -120: must be in [-90, 90] N\n"
      "s.yaml:8: commands[0].signal: OPEN: expected AO, AC, APO, APC or EMERGENCY (Tab. 5.4)");
}

TEST(ScenarioLoaderTest, MissingParameterFileIsNamed) {
  auto s = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: no_such_door.yaml}
simulation: {duration: 2.0}
)");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("s.yaml:3: door.params: no_such_door.yaml: no such file"),
            std::string::npos)
      << s.message();
}

TEST(ScenarioLoaderTest, ParameterSetOfTheWrongDoorTypeIsRejected) {
  auto s = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: two_link, params: psd_reference.yaml}
simulation: {duration: 2.0}
)");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("parameter set is for the other door type"), std::string::npos)
      << s.message();
}

TEST(ScenarioLoaderTest, SwingOnlyActionsAndExpectationsAreRejectedForTwoDofDoors) {
  auto s = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: pivotable_sliding, params: psd_reference.yaml}
simulation: {duration: 2.0}
user:
  - {at: 0.1, action: move_to, target: 0.5}
expect:
  - {kind: final_angle, min: 0.1, max: 0.2}
)");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("s.yaml:6: user[0].action: move_to"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("s.yaml:8: expect[0].kind: final_angle: a two-DOF door has "
                             "final_joints"),
            std::string::npos)
      << s.message();
}

TEST(ScenarioLoaderTest, HeldButtonsNeedADuration) {
  auto s = Parse(std::string(kMinimal) + "commands:\n  - {at: 0.5, signal: APO}\n");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("commands[0].duration: <missing>: required"), std::string::npos)
      << s.message();
}

// The hand grips the door: a lever farther from the hinge axis than any point of the door is
// refused. The shipped hull's farthest point is its rear edge, 1.36 m behind the hinge and up
// to 0.15 m inboard: about 1.37 m from the axis.
TEST(ScenarioLoaderTest, LeverLongerThanTheDoorHullIsRefused) {
  auto s = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml, geometry: door_geometry_bmw6.yaml}
simulation: {duration: 2.0}
user:
  - {at: 0.1, action: push, force: 40, release_angle: 0.9, lever: 1.3}
  - {at: 0.5, action: push, force: 40, release_angle: 0.9, lever: 1.5}
  - {at: 1.0, action: profile, lever: 1.9, keys: [[0, 0], [0.2, 10]]}
)");
  ASSERT_FALSE(s);
  const std::string& m = s.message();
  EXPECT_EQ(m.find("user[0].lever"), std::string::npos) << "1.3 m lies on the door: " << m;
  EXPECT_NE(m.find("s.yaml:7: user[1].lever: 1.5: longer than the door: the door hull's "
                   "farthest point is 1.3"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("s.yaml:8: user[2].lever: 1.9: longer than the door"), std::string::npos) << m;
}

// Without a hull the door reaches as far as the parameter set's outer handle (1.1 m, r_max of
// thesis 4.2.1.1), and a lever means nothing for a release.
TEST(ScenarioLoaderTest, WithoutGeometryTheOuterHandleBoundsTheLever) {
  auto s = Parse(std::string(kMinimal) + R"(user:
  - {at: 0.1, action: move_to, target: 0.5, lever: 1.2}
  - {at: 0.5, action: push, force: -40, release_angle: 0.2, lever: 1.1}
  - {at: 0.9, action: release, lever: 0.7}
)");
  ASSERT_FALSE(s);
  const std::string& m = s.message();
  EXPECT_NE(m.find("s.yaml:6: user[0].lever: 1.2: longer than the door: without door.geometry "
                   "the door reaches as far as its outer handle, 1.1 m"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("user[1].lever"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:8: user[2].lever: 0.7: only push, move_to and a swing door's "
                   "profile act at a lever"),
            std::string::npos)
      << m;
}

TEST(ScenarioLoaderTest, ActuatorNoneIsAPassiveDoor) {
  auto passive = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml, actuator: none}
simulation: {duration: 2.0}
)");
  ASSERT_TRUE(passive) << passive.message();
  EXPECT_TRUE(passive->door.passive);
  EXPECT_TRUE(passive->door.actuator_path.empty());
  auto driven = Parse(kMinimal);
  ASSERT_TRUE(driven) << driven.message();
  EXPECT_FALSE(driven->door.passive) << "no actuator key: the simulated drive";
  auto bad = Parse(R"(schema: activedoor.scenario/1
name: t
door: {type: swing, params: swing_door_bmw3_like.yaml, actuator: [none]}
simulation: {duration: 2.0}
)");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("s.yaml:3: door.actuator: [1 entries]: expected text"),
            std::string::npos)
      << bad.message();
}

TEST(ScenarioLoaderTest, FinalJointsOnASwingDoorIsRefusedByName) {
  auto s = Parse(std::string(kMinimal) + R"(expect:
  - {kind: final_joints, min: [0, 0], max: [1, 1]}
)");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("s.yaml:6: expect[0].kind: final_joints: a swing door has "
                             "final_angle"),
            std::string::npos)
      << s.message();
}

// Plan-view check of the shipped door footprint (hull extent in x and y of the door frame)
// against a sphere or a vertical cylinder: the distance from the centre to the footprint
// rectangle. Adequate here because every obstacle spans the door's height.
double FootprintDistance(const DoorPose& pose, const DoorGeometry& g, const Eigen::Vector3d& c) {
  const Eigen::Vector3d local = pose.rotation.transpose() * (c - pose.origin);
  const double dx = std::max({g.hull_min().x() - local.x(), 0.0, local.x() - g.hull_max().x()});
  const double dy = std::max({g.hull_min().y() - local.y(), 0.0, local.y() - g.hull_max().y()});
  return std::hypot(dx, dy);
}

TEST(ScenarioGeometryTest, TwoLinkSceneHasAFreeNarrowParallelPathAndABlockedSwing) {
  auto s = LoadScenario(test::ScenariosPath("tld_s4_four_spheres.yaml"), kParams);
  ASSERT_TRUE(s) << s.message();
  auto params = LoadTwoDofDoorParams(s->door.params_path);
  ASSERT_TRUE(params);
  auto plant = TwoDofDoorPlant::Create(*params);
  ASSERT_TRUE(plant);
  auto geometry = DoorGeometry::Load(s->door.geometry_path);
  ASSERT_TRUE(geometry);
  const auto clearance = [&](const Eigen::Vector2d& q) {
    plant->Reset({q, Eigen::Vector2d::Zero()});
    double c = 1e9;
    for (const Obstacle& o : s->obstacles) {
      c = std::min(c, FootprintDistance(plant->DoorPoseInCar(), *geometry, o.center) - o.radius);
    }
    return c;
  };
  const Eigen::Vector2d goal = s->commands[0].goal;
  EXPECT_GT(clearance({0.0, 0.0}), 0.0) << "start free";
  EXPECT_GT(clearance(goal), 0.0) << "goal free";
  EXPECT_LT(clearance(goal), 0.10) << "goal close to spheres 3 and 4";
  // The parallel opening q2 = -q1 (then on to the goal) is free, but narrowly so ...
  double narrowest = 1e9;
  for (double q1 = 0.0; q1 <= goal(0); q1 += 0.005) {
    narrowest = std::min(narrowest, clearance({q1, -q1}));
  }
  EXPECT_GT(narrowest, 0.0);
  EXPECT_LT(narrowest, 0.05);
  // ... and swinging the door out by 0.1 rad off it at q1 = 0.7 collides with sphere 2.
  EXPECT_LT(clearance({0.7, -0.7 + 0.1}), 0.0);
  EXPECT_LT(clearance({0.3, 0.0}), 0.0) << "a plain swing is blocked";
}

TEST(ScenarioGeometryTest, OpeningScenesAreFreeClosedAndBlockedAtTheirContactAngle) {
  const SwingDoorParams door = test::DefaultDoor();
  auto geometry = DoorGeometry::Load(test::ParamsPath("door_geometry_bmw6.yaml"));
  ASSERT_TRUE(geometry);
  for (const char* f : {"d2_2_pillar.yaml", "d2_3_bunch_of_flowers.yaml"}) {
    auto s = LoadScenario(test::ScenariosPath(f), kParams);
    ASSERT_TRUE(s) << s.message();
    const double contact = s->expectations.back().max;  // final_angle.max: first contact
    const auto clearance = [&](double phi) {
      double c = 1e9;
      for (const Obstacle& o : s->obstacles) {
        c = std::min(c,
                     FootprintDistance(SwingDoorPose(door, phi), *geometry, o.center) - o.radius);
      }
      return c;
    };
    EXPECT_GT(clearance(0.0), 0.0) << f;
    EXPECT_GT(clearance(contact - 0.02), 0.0) << f;
    EXPECT_LT(clearance(contact + 0.02), 0.0) << f;
  }
}

TEST(ScenarioRunTest, ClosingPushValidationSceneLatchesTheDoor) {
  // Plant and virtual hand driven by the scenario's data: the push of 4.2.1.10.
  auto s = LoadScenario(test::ScenariosPath("closing_push_validation.yaml"), kParams);
  ASSERT_TRUE(s) << s.message();
  auto params = LoadSwingDoorParams(s->door.params_path);
  ASSERT_TRUE(params);
  auto plant = SwingDoorPlant::Create(*params);
  ASSERT_TRUE(plant);
  plant->SetVehicleInclination(s->vehicle);
  plant->Reset({s->door.initial_angle, 0.0, s->door.initially_latched});
  const UserAction& push = s->user.at(0);
  auto hand = VirtualHand::Create({.lever = push.lever});
  ASSERT_TRUE(hand);
  bool pushed = false;
  double latched_at = -1.0;
  double max_speed = 0.0;
  for (double t = 0.0; t < s->duration; t += s->step) {
    if (!pushed && t >= push.at) {
      hand->Push(push.force, push.release_angle);
      pushed = true;
    }
    const HandOutput out = hand->Update(s->step, plant->state().angle, plant->state().velocity);
    plant->Step(s->step, {out.torque, 0.0});
    max_speed = std::max(max_speed, std::abs(plant->state().velocity));
    if (latched_at < 0 && plant->state().latched) latched_at = t;
  }
  const Expectation& latched = s->expectations.at(0);
  ASSERT_EQ(latched.kind, ExpectationKind::kLatched);
  EXPECT_GE(latched_at, 0.0);
  EXPECT_LE(latched_at, latched.by);
  EXPECT_LE(max_speed, s->expectations.at(1).value);  // phi_dot < 5 rad/s (4.2.2.2)
}

}  // namespace
}  // namespace activedoor::sim
