// The contact expectations on a synthetic trace: a post (rigid) touched twice and a hand
// (compliant) clamped; each expectation judges the obstacles it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "activedoor/sim/runner/expectations.h"

namespace activedoor::sim {
namespace {

RunTrace TwoContacts() {
  RunTrace trace;
  trace.obstacles = {{.name = "post", .rigid = true}, {.name = "hand", .rigid = false}};
  for (int i = 0; i < 100; ++i) {
    TraceSample s;
    s.t = 0.001 * (i + 1);
    const bool on_post = (i >= 10 && i < 20) || (i >= 50 && i < 55);
    const double post_gap = on_post ? -0.002 : 0.01;
    s.clearance = post_gap;
    trace.samples.push_back(s);
    trace.obstacle_gaps.insert(trace.obstacle_gaps.end(), {post_gap, i >= 70 ? -0.01 : 0.2});
    trace.obstacle_forces.insert(trace.obstacle_forces.end(),
                                 {on_post ? (i < 20 ? 2000.0 : 500.0) : 0.0, i >= 70 ? 80.0 : 0.0});
  }
  trace.impacts = {{.obstacle = 0, .t = 0.011, .speed = 1.2, .normal_speed = 1.5},
                   {.obstacle = 0, .t = 0.051, .speed = 0.3, .normal_speed = 0.4},
                   {.obstacle = 1, .t = 0.071, .speed = 2.0, .normal_speed = 0.6}};
  return trace;
}

ExpectationResult Check(const RunTrace& trace, ExpectationKind kind, double value,
                        const std::string& obstacle = "") {
  Scenario scenario;
  Expectation x;
  x.kind = kind;
  x.value = value;
  x.obstacle = obstacle;
  scenario.expectations = {x};
  auto results = Evaluate(scenario, trace);
  EXPECT_TRUE(results) << results.message();
  return results ? results->at(0) : ExpectationResult{};
}

TEST(MaxImpactSpeed, IsTheFastestTouchOfARigidObstacle) {
  const RunTrace trace = TwoContacts();
  // The hand's 2 rad/s do not count: it is compliant (max_clamping_force judges it).
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxImpactSpeed, 1.2).passed);
  const ExpectationResult r = Check(trace, ExpectationKind::kMaxImpactSpeed, 1.0);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.measured.find("2 contact(s), fastest 1.2000 rad/s"), std::string::npos) << r.measured;
}

TEST(MaxImpactSpeed, PassesWhenNothingIsTouched) {
  RunTrace trace = TwoContacts();
  trace.impacts.clear();
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxImpactSpeed, 0.0).passed);
}

TEST(MaxContactForce, IsTheLargestForceOfARigidObstacle) {
  const RunTrace trace = TwoContacts();
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxContactForce, 2000.0, "post").passed);
  EXPECT_FALSE(Check(trace, ExpectationKind::kMaxContactForce, 1999.0).passed);
}

// Two rigid obstacles: the door touches only `a`; judged by name, `b` stays clear.
RunTrace TouchesOnlyA() {
  RunTrace trace;
  trace.obstacles = {{.name = "a", .rigid = true}, {.name = "b", .rigid = true}};
  for (int i = 0; i < 50; ++i) {
    TraceSample s;
    s.t = 0.001 * (i + 1);
    const double a = i >= 20 && i < 30 ? -0.001 : 0.02;
    const double b = 0.05 - 0.0005 * i;  // comes within 0.0255 m
    s.clearance = std::min(a, b);
    trace.samples.push_back(s);
    trace.obstacle_gaps.insert(trace.obstacle_gaps.end(), {a, b});
    trace.obstacle_forces.insert(trace.obstacle_forces.end(), {a < 0 ? 1000.0 : 0.0, 0.0});
  }
  return trace;
}

TEST(NoCollision, JudgesTheNamedObstacleByItsOwnGap) {
  const RunTrace trace = TouchesOnlyA();
  EXPECT_FALSE(Check(trace, ExpectationKind::kNoCollision, 0.0).passed) << "a was touched";
  EXPECT_FALSE(Check(trace, ExpectationKind::kNoCollision, 0.0, "a").passed);
  EXPECT_TRUE(Check(trace, ExpectationKind::kNoCollision, 0.0, "b").passed);
  EXPECT_TRUE(Check(trace, ExpectationKind::kMinClearance, 0.0255, "b").passed);
  EXPECT_FALSE(Check(trace, ExpectationKind::kMinClearance, 0.026, "b").passed);
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxContactForce, 0.0, "b").passed);
  EXPECT_FALSE(Check(trace, ExpectationKind::kMaxContactForce, 999.0, "a").passed);
}

TEST(MaxClampingForce, JudgesTheNamedBodyPartByItsOwnForce) {
  RunTrace trace = TwoContacts();
  std::vector<double> gaps, forces;  // a third obstacle, a foot never touched
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    gaps.insert(gaps.end(), {trace.Gap(i, 0), trace.Gap(i, 1), 0.1});
    forces.insert(forces.end(), {trace.Force(i, 0), trace.Force(i, 1), 0.0});
    trace.samples[i].clamping_force = trace.Force(i, 1);
  }
  trace.obstacles.push_back({.name = "foot", .rigid = false});
  trace.obstacle_gaps = gaps;
  trace.obstacle_forces = forces;
  EXPECT_FALSE(Check(trace, ExpectationKind::kMaxClampingForce, 50.0).passed) << "the hand: 80 N";
  EXPECT_FALSE(Check(trace, ExpectationKind::kMaxClampingForce, 50.0, "hand").passed);
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxClampingForce, 50.0, "foot").passed);
}

TEST(ContactExpectations, ATraceWithoutItsPerObstacleSeriesFails) {
  RunTrace trace = TwoContacts();
  trace.obstacle_forces.clear();
  const ExpectationResult r = Check(trace, ExpectationKind::kMaxContactForce, 1e9);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.measured.find("lacks the per-obstacle"), std::string::npos) << r.measured;
  EXPECT_FALSE(Check(trace, ExpectationKind::kNoCollision, 0.0, "post").passed);
}

TEST(MaxImpactSpeed, AnImpactOnAnUnknownObstacleIsNotJudged) {
  RunTrace trace = TwoContacts();
  trace.impacts.push_back({.obstacle = 7, .t = 0.09, .speed = 9.0, .normal_speed = 9.0});
  trace.impacts.push_back({.obstacle = -1, .t = 0.09, .speed = 9.0, .normal_speed = 9.0});
  EXPECT_TRUE(Check(trace, ExpectationKind::kMaxImpactSpeed, 1.2).passed);
}

}  // namespace
}  // namespace activedoor::sim
