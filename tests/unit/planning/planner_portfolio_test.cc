// The portfolio's race: the first exact solution wins and the others are stopped by it (with a
// budget no test would wait for, returning at all proves it); the ranking keeps the planner that
// wins; LazyPRM keeps its roadmap while the obstacles stay and loses it when they change.
#include "activedoor/planning/planner_portfolio.h"

#include <gtest/gtest.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "activedoor/planning/path_planner.h"
#include "door_scene.h"

namespace activedoor::planning {
namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;

// RRT* optimising path length towards a cost of 0 never finishes on its own: it returns only
// when its termination condition fires.
PlannerSpec NeverDone() {
  return {"RRTstar",
          [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTstar>(si); },
          false};
}
PlannerSpec Connect() {
  return {"RRTConnect",
          [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); },
          false};
}
PlannerSpec Lazy() {
  return {"LazyPRM",
          [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRM>(si); },
          true};
}

std::unique_ptr<PathPlanner> MakePlanner(std::vector<PlannerSpec> specs,
                                         PortfolioParams portfolio) {
  PlanningParams params = DefaultPlanningParams(testing::Scenario4().type);
  params.portfolio = portfolio;
  auto planner = PathPlanner::Create(testing::Scenario4().links, params, std::move(specs));
  EXPECT_TRUE(planner.ok()) << planner.message();
  EXPECT_TRUE(planner.value()->SetObstacles(testing::Scenario4().obstacles).ok());
  return std::move(planner.value());
}

PlanRequest Request() {
  PlanRequest r;
  r.start = testing::Scenario4().start;
  r.goal = testing::Scenario4().goal;
  r.plan_budget = 1e6;  // [s] only the winner's flag can end this race in a test's lifetime
  r.simplify_budget = 0.0;
  return r;
}

TEST(PlannerPortfolio, FirstExactSolutionWinsAndStopsTheOthers) {
  auto planner = MakePlanner({NeverDone(), Connect()}, PortfolioParams{});
  auto plan = planner->Plan(Request());
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_EQ(plan->winner, "RRTConnect");
  const PlannerOutcome& loser = plan->portfolio.outcomes[0];
  const PlannerOutcome& winner = plan->portfolio.outcomes[1];
  EXPECT_TRUE(winner.won);
  EXPECT_TRUE(winner.exact);
  EXPECT_FALSE(winner.cancelled);
  EXPECT_TRUE(loser.raced);
  EXPECT_FALSE(loser.won);
  EXPECT_TRUE(loser.cancelled);  // it returned after the winner's flag, and only then
  EXPECT_GT(loser.checks, 0U);   // it did run alongside
}

TEST(PlannerPortfolio, KeepsTheFastestAfterTheExplorationRuns) {
  PortfolioParams p;
  p.keep_fastest = 1;
  p.warmup = 2;
  p.explore_every = 3;
  auto planner = MakePlanner({NeverDone(), Connect()}, p);
  // Without observations the order of the specs decides.
  EXPECT_EQ(planner->portfolio().Fastest(), std::vector<std::string>{"RRTstar"});
  std::vector<bool> both_raced;
  for (int run = 0; run < 6; ++run) {
    auto plan = planner->Plan(Request());
    ASSERT_TRUE(plan.ok()) << plan.message();
    EXPECT_EQ(plan->winner, "RRTConnect");
    both_raced.push_back(plan->portfolio.outcomes[0].raced);
    EXPECT_EQ(plan->portfolio.exploration, plan->portfolio.outcomes[0].raced);
  }
  // Runs 0, 1 (warm-up) and 2, 5 (every third after it) explore; 3, 4 race the fastest only.
  EXPECT_EQ(both_raced, (std::vector<bool>{true, true, true, false, false, true}));
  EXPECT_EQ(planner->portfolio().Fastest(), std::vector<std::string>{"RRTConnect"});
}

TEST(PlannerPortfolio, LazyPrmKeepsItsRoadmapWhileTheObstaclesStayAndDropsItWhenTheyChange) {
  auto planner = MakePlanner({Lazy()}, PortfolioParams{});
  // A query into the corridor's wide mouth: a uniform roadmap through the whole corridor would
  // take LazyPRM seconds to tens of seconds.
  PlanRequest request = Request();
  request.goal = {0.6, -0.6};
  auto first = planner->Plan(request);
  ASSERT_TRUE(first.ok()) << first.message();
  const std::size_t roadmap = first->portfolio.outcomes[0].roadmap_vertices;
  ASSERT_GT(roadmap, 2U);

  ASSERT_TRUE(planner->SetObstacles(testing::Scenario4().obstacles).ok());  // the same set again
  request.goal = {0.55, -0.55};
  auto second = planner->Plan(request);
  ASSERT_TRUE(second.ok()) << second.message();
  EXPECT_GE(second->portfolio.outcomes[0].vertices_before, roadmap - 2);  // less the old query

  std::vector<collision::Obstacle> moved = testing::Scenario4().obstacles;
  moved[0].position.x() += 0.01;
  ASSERT_TRUE(planner->SetObstacles(moved).ok());
  EXPECT_EQ(planner->portfolio().PlannerVertices(0), 0U);
  auto third = planner->Plan(request);
  ASSERT_TRUE(third.ok()) << third.message();
  EXPECT_EQ(third->portfolio.outcomes[0].vertices_before, 0U);
}

}  // namespace
}  // namespace activedoor::planning
