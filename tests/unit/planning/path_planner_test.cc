// Scenario 4 (thesis 3.2.3.4, the two-link door among four spheres) is solved with a path whose
// every state, interpolated far finer than the motion check, keeps a clearance > 0; impossible
// queries are errors naming why; the trajectory follows the path within the rate limits.
#include "activedoor/planning/path_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "activedoor/planning/door_validity_checker.h"
#include "door_scene.h"

namespace activedoor::planning {
namespace {

std::unique_ptr<PathPlanner> MakePlanner() {
  auto planner = PathPlanner::Create(testing::Scenario4().links,
                                     DefaultPlanningParams(testing::Scenario4().type));
  EXPECT_TRUE(planner.ok()) << planner.message();
  EXPECT_TRUE(planner.value()->SetObstacles(testing::Scenario4().obstacles).ok());
  return std::move(planner.value());
}

PlanRequest Request(const Eigen::Vector2d& goal) {
  PlanRequest r;
  r.start = testing::Scenario4().start;
  r.goal = goal;
  r.plan_budget = 30.0;  // generous: the tests assert outcomes, never time
  r.simplify_budget = 0.05;
  return r;
}

// [joint-space distance] About 0.5 mm of link motion: a tenth of the motion check's step.
constexpr double kDenseStep = 2e-4;

TEST(PathPlanner, Scenario4PathIsFoundAndEveryInterpolatedStateKeepsClearance) {
  auto planner = MakePlanner();
  auto plan = planner->Plan(Request(testing::Scenario4().goal));
  ASSERT_TRUE(plan.ok()) << plan.message();
  ASSERT_GE(plan->path.size(), 2U);
  EXPECT_NEAR((plan->path.front() - testing::Scenario4().start).norm(), 0.0, 1e-9);
  EXPECT_NEAR((plan->path.back() - testing::Scenario4().goal).norm(), 0.0, 1e-9);
  EXPECT_LE(plan->length, plan->raw_length + 1e-9);
  const double step = kDenseStep;
  double least = std::numeric_limits<double>::infinity();
  int states = 0;
  for (const auto* path : {&plan->raw_path, &plan->path}) {
    for (std::size_t k = 0; k + 1 < path->size(); ++k) {
      const Eigen::Vector2d a = (*path)[k];
      const Eigen::Vector2d b = (*path)[k + 1];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int i = 0; i <= n; ++i) {
        const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(i) / n);
        ASSERT_EQ(testing::Scenario4().links->limits().Violation(q), "") << "segment " << k;
        const double c = planner->checker().Clearance(q);
        ASSERT_GT(c, 0.0) << "q = " << q.transpose();
        least = std::min(least, c);
        ++states;
      }
    }
  }
  // The certificate of the motion check: half the safety margin between checked states.
  EXPECT_GE(least, 0.5 * DefaultPlanningParams(testing::Scenario4().type).safety_margin - 1e-6);
  RecordProperty("least_clearance_mm", std::to_string(least * 1e3));
  RecordProperty("states_checked", std::to_string(states));
}

TEST(PathPlanner, Scenario4FreeSpaceIsANarrowCorridorAlongTheParallelWall) {
  // What makes the scene hard (and the test above worth something): the free space is a thin
  // band along the virtual wall q2 = -q1, under 2 cm wide in the workspace near q1 = 0.8 rad,
  // and a tenth of a radian off it the door strikes sphere 2.
  auto planner = MakePlanner();
  double narrowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 100; ++i) {
    narrowest =
        std::min(narrowest, planner->checker().Clearance(testing::Scenario4().goal * (i / 100.0)));
  }
  EXPECT_LT(narrowest, 0.02);
  EXPECT_GT(narrowest, DefaultPlanningParams(testing::Scenario4().type).safety_margin);
  EXPECT_FALSE(planner->checker().IsValid({0.8, -0.7}));
  EXPECT_FALSE(planner->checker().IsValid({0.4, -0.2}));
}

TEST(PathPlanner, GoalInsideAnObstacleIsAnErrorNamingTheObstacle) {
  auto planner = MakePlanner();
  // Turned out at q1 = 1.2, q2 = -0.6 the door's rear end reaches through sphere 2.
  const Eigen::Vector2d goal(1.2, -0.6);
  ASSERT_FALSE(planner->checker().IsValid(goal));
  auto plan = planner->Plan(Request(goal));
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.message().find("the goal (1.2, -0.6) is invalid"), std::string::npos)
      << plan.message();
  EXPECT_NE(plan.message().find("of obstacle"), std::string::npos) << plan.message();
}

TEST(PathPlanner, GoalOutsideTheJointLimitsIsAnErrorNamingTheLimit) {
  auto planner = MakePlanner();
  auto plan = planner->Plan(Request({1.45, -1.60}));
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.message().find("outside the joint limits: q2 = -1.6 is below its lower limit"),
            std::string::npos)
      << plan.message();
}

TEST(PathPlanner, TrajectoryFollowsThePathWithinTheRateLimits) {
  auto planner = MakePlanner();
  auto plan = planner->Plan(Request(testing::Scenario4().goal));
  ASSERT_TRUE(plan.ok()) << plan.message();
  const JointTrajectory& t = plan->trajectory;
  const JointRateLimits rates = DefaultPlanningParams(testing::Scenario4().type).rates;
  ASSERT_GT(t.duration(), 0.0);
  for (double time = 0.0; time <= t.duration(); time += 1e-3) {
    const JointSample s = t.At(time);
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.qd(j)), rates.max_velocity(j) * (1 + 1e-12));
      ASSERT_LE(std::abs(s.qdd(j)), rates.max_acceleration(j) * (1 + 1e-12));
    }
    ASSERT_GT(planner->checker().Clearance(s.q), 0.0) << "t = " << time;
  }
  EXPECT_NEAR((t.At(t.duration()).q - testing::Scenario4().goal).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace activedoor::planning
