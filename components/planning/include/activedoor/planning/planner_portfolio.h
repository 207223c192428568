// The Generalized OR portfolio (thesis 3.2.4): different planners run on the same query at once,
// each in its own thread on its own SpaceInformation over one shared state space; the first to
// find an exact solution wins and raises a flag that every other planner's termination
// condition watches, so they stop. The portfolio then joins every thread before it returns.
//
// Adaptation: "fastest" is "first to an exact solution", which is what winning a race means.
// The portfolio keeps each planner's wins over the last `window` exploration runs. The first
// `warmup` runs and every `explore_every`-th run after them are exploration runs, in which every
// planner races; in the other runs only the `keep_fastest` planners with the most wins race
// (ties: the order of the specs). Ranking on wins needs no clock and does not move with the
// load of the host as long as the ranking is clear.
//
// Roadmaps: a planner spec'd with keep_roadmap (LazyPRM) keeps its roadmap from query to query
// and only drops its query vertices; SetValidity means the obstacles changed and clears
// every planner, roadmaps included. Every other planner starts each query afresh.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"

namespace activedoor::planning {

struct PlannerSpec {
  std::string name;
  std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)> make;
  bool keep_roadmap = false;
};

// RRTConnect, RRT, BiEST, KPIECE1 and LazyPRM (roadmap kept).
std::vector<PlannerSpec> DefaultPlanners();

struct PortfolioParams {
  std::size_t keep_fastest = 2;    // planners racing outside exploration runs
  std::size_t warmup = 5;          // first runs that are exploration runs
  std::size_t explore_every = 10;  // later: every n-th run is one
  std::size_t window = 20;         // exploration runs the ranking remembers
};
runtime::Status Validate(const PortfolioParams& p);

struct PlannerOutcome {
  std::string name;
  bool raced = false;
  bool exact = false;  // it returned an exact solution
  bool won = false;
  bool cancelled = false;           // it returned after the winner raised the flag, without winning
  std::uint64_t checks = 0;         // validity checks of this query
  std::size_t vertices_before = 0;  // planner data vertices as the query starts (kept roadmap)
  std::size_t roadmap_vertices = 0;  // planner data vertices after the query
};

struct PortfolioResult {
  std::vector<Eigen::Vector2d> path;  // the winner's waypoints, start to goal
  int winner = -1;
  bool exploration = false;
  std::vector<PlannerOutcome> outcomes;  // one per spec, in spec order
};

// Sets the state validity checker and motion validator of one planner's SpaceInformation.
using ValidityFactory = std::function<void(const ompl::base::SpaceInformationPtr&)>;

class PlannerPortfolio {
 public:
  // `resolution` [joint-space distance]: the motion check's longest step.
  PlannerPortfolio(ompl::base::StateSpacePtr space, std::vector<PlannerSpec> specs,
                   PortfolioParams params, double resolution);

  // The obstacles changed: a new checker for every planner, roadmaps cleared.
  void SetValidity(const ValidityFactory& factory);

  // Races the planners for at most `budget` [s] (OMPL's clock). Fails when no planner found an
  // exact solution in time, naming the budget.
  runtime::Expected<PortfolioResult> Solve(const Eigen::Vector2d& start,
                                           const Eigen::Vector2d& goal, double budget);

  // Planners that race in the next non-exploration run, in spec order.
  std::vector<std::string> Fastest() const;
  std::size_t runs() const { return runs_; }
  // Vertices of planner `index`'s planner data now (its roadmap or tree).
  std::size_t PlannerVertices(std::size_t index) const;
  const std::vector<PlannerSpec>& specs() const { return specs_; }

 private:
  struct Slot {
    PlannerSpec spec;
    ompl::base::SpaceInformationPtr si;
    ompl::base::PlannerPtr planner;
  };
  std::vector<std::size_t> FastestIndices() const;

  ompl::base::StateSpacePtr space_;
  std::vector<PlannerSpec> specs_;
  PortfolioParams params_;
  std::vector<Slot> slots_;
  std::size_t runs_ = 0;
  std::deque<int> recent_winners_;  // of exploration runs, newest last
};

}  // namespace activedoor::planning
