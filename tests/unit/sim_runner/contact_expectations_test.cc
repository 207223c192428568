// The contact expectations on a synthetic trace: a post (rigid) touched twice and a hand
// (compliant) clamped; each expectation judges the obstacles it names.
#include <gtest/gtest.h>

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

TEST(NoCollision, JudgesTheNamedObstacleByItsOwnGap) {
  const RunTrace trace = TwoContacts();
  EXPECT_FALSE(Check(trace, ExpectationKind::kNoCollision, 0.0).passed) << "the post was touched";
  EXPECT_FALSE(Check(trace, ExpectationKind::kNoCollision, 0.0, "hand").passed);
  RunTrace clear = trace;
  for (std::size_t i = 0; i < clear.samples.size(); ++i) {
    clear.obstacle_gaps[2 * i] = 0.01;  // the post never touched
    clear.samples[i].clearance = 0.01;
  }
  EXPECT_TRUE(Check(clear, ExpectationKind::kNoCollision, 0.0, "post").passed);
  EXPECT_FALSE(Check(clear, ExpectationKind::kMinClearance, 0.02, "post").passed);
  EXPECT_TRUE(Check(clear, ExpectationKind::kMinClearance, 0.01, "post").passed);
}

}  // namespace
}  // namespace activedoor::sim
