#include "activedoor/planning/planner_portfolio.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <thread>

#include "activedoor/planning/door_validity_checker.h"

namespace activedoor::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The joints themselves as KPIECE1's projection (set on the planner: a space's setup
// re-registers its own default projection), in cells of a tenth of each joint's range.
// Written element by element: Debian's OMPL 1.5.2 is built with Eigen's assertions on, and its
// RealVector default projections assign to the Eigen::Ref they are given, which asserts
// (ompl/ompl#915).
class JointProjection final : public ob::ProjectionEvaluator {
 public:
  explicit JointProjection(const ob::StateSpacePtr& space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    const ob::RealVectorBounds& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    cellSizes_ = {0.1 * (b.high[0] - b.low[0]), 0.1 * (b.high[1] - b.low[1])};
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    projection(0) = s->values[0];
    projection(1) = s->values[1];
  }
};

}  // namespace

std::vector<PlannerSpec> DefaultPlanners() {
  return {
      {"RRTConnect",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); },
       false},
      {"RRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); },
       false},
      {"BiEST", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BiEST>(si); },
       false},
      {"KPIECE1",
       [](const ob::SpaceInformationPtr& si) {
         auto planner = std::make_shared<og::KPIECE1>(si);
         planner->setProjectionEvaluator(std::make_shared<JointProjection>(si->getStateSpace()));
         return planner;
       },
       false},
      {"LazyPRM",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRM>(si); }, true},
  };
}

runtime::Status Validate(const PortfolioParams& p) {
  if (p.keep_fastest == 0) return runtime::Error{"planning: portfolio.keep_fastest must be >= 1"};
  if (p.explore_every == 0) return runtime::Error{"planning: portfolio.explore_every must be >= 1"};
  if (p.window == 0) return runtime::Error{"planning: portfolio.window must be >= 1"};
  return runtime::Status::Ok();
}

PlannerPortfolio::PlannerPortfolio(ob::StateSpacePtr space, std::vector<PlannerSpec> specs,
                                   PortfolioParams params, double resolution)
    : space_(std::move(space)), specs_(std::move(specs)), params_(params) {
  const double fraction = resolution / space_->getMaximumExtent();
  for (const PlannerSpec& spec : specs_) {
    Slot slot;
    slot.spec = spec;
    slot.si = std::make_shared<ob::SpaceInformation>(space_);
    slot.si->setStateValidityCheckingResolution(fraction);
    slots_.push_back(std::move(slot));
  }
}

void PlannerPortfolio::SetValidity(const ValidityFactory& factory) {
  for (Slot& slot : slots_) {
    factory(slot.si);
    slot.si->setup();
    // A new planner rather than clear(): the old one's roadmap edges were checked against the
    // old obstacles.
    slot.planner = slot.spec.make(slot.si);
    slot.planner->setup();
  }
}

std::vector<std::size_t> PlannerPortfolio::FastestIndices() const {
  std::vector<std::size_t> wins(slots_.size(), 0);
  for (int w : recent_winners_) {
    if (w >= 0) ++wins[static_cast<std::size_t>(w)];
  }
  std::vector<std::size_t> order(slots_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return wins[a] > wins[b]; });
  order.resize(std::min(order.size(), params_.keep_fastest));
  std::sort(order.begin(), order.end());
  return order;
}

std::size_t PlannerPortfolio::PlannerVertices(std::size_t index) const {
  const Slot& slot = slots_.at(index);
  if (!slot.planner) return 0;
  ob::PlannerData data(slot.si);
  slot.planner->getPlannerData(data);
  return data.numVertices();
}

std::vector<std::string> PlannerPortfolio::Fastest() const {
  std::vector<std::string> names;
  for (std::size_t i : FastestIndices()) names.push_back(slots_[i].spec.name);
  return names;
}

runtime::Expected<PortfolioResult> PlannerPortfolio::Solve(const Eigen::Vector2d& start,
                                                           const Eigen::Vector2d& goal,
                                                           double budget) {
  if (slots_.empty() || !slots_.front().planner) {
    return runtime::Error{"planning: the portfolio has no planners or no validity checker yet"};
  }
  PortfolioResult result;
  result.exploration =
      runs_ < params_.warmup || (runs_ - params_.warmup) % params_.explore_every == 0;
  std::vector<std::size_t> racing(slots_.size());
  std::iota(racing.begin(), racing.end(), 0);
  if (!result.exploration) racing = FastestIndices();

  result.outcomes.resize(slots_.size());
  std::vector<std::uint64_t> checks_before(slots_.size(), 0);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    result.outcomes[i].name = slots_[i].spec.name;
    const auto* checker =
        dynamic_cast<const DoorValidityChecker*>(slots_[i].si->getStateValidityChecker().get());
    checks_before[i] = checker != nullptr ? checker->checks() : 0;
  }
  for (std::size_t i : racing) {
    Slot& slot = slots_[i];
    if (slot.spec.keep_roadmap) {
      slot.planner->clearQuery();
    } else {
      slot.planner->clear();
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(slot.si);
    ob::ScopedState<ob::RealVectorStateSpace> s(space_), g(space_);
    s[0] = start(0);
    s[1] = start(1);
    g[0] = goal(0);
    g[1] = goal(1);
    pdef->setStartAndGoalStates(s, g);
    slot.planner->setProblemDefinition(pdef);
    result.outcomes[i].raced = true;
    result.outcomes[i].vertices_before = PlannerVertices(i);
  }

  std::atomic<int> winner{-1};
  std::atomic<bool> cancel{false};
  const ob::PlannerTerminationCondition cancelled([&cancel] { return cancel.load(); });
  const ob::PlannerTerminationCondition ptc =
      ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(budget), cancelled);
  std::vector<std::thread> threads;
  threads.reserve(racing.size());
  for (std::size_t i : racing) {
    threads.emplace_back([&, i] {
      Slot& slot = slots_[i];
      const ob::PlannerStatus status = slot.planner->solve(ptc);
      PlannerOutcome& outcome = result.outcomes[i];
      outcome.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
      int none = -1;
      if (outcome.exact && winner.compare_exchange_strong(none, static_cast<int>(i))) {
        outcome.won = true;
        cancel.store(true);
      } else {
        outcome.cancelled = cancel.load();
      }
    });
  }
  for (std::thread& t : threads) t.join();

  for (std::size_t i : racing) {
    const auto* checker =
        dynamic_cast<const DoorValidityChecker*>(slots_[i].si->getStateValidityChecker().get());
    if (checker != nullptr) result.outcomes[i].checks = checker->checks() - checks_before[i];
    ob::PlannerData data(slots_[i].si);
    slots_[i].planner->getPlannerData(data);
    result.outcomes[i].roadmap_vertices = data.numVertices();
  }

  ++runs_;
  result.winner = winner.load();
  if (result.exploration) {
    recent_winners_.push_back(result.winner);
    while (recent_winners_.size() > params_.window) recent_winners_.pop_front();
  }
  if (result.winner < 0) {
    return runtime::Error{"planning: no planner found an exact path within the budget of " +
                          std::to_string(budget) + " s"};
  }
  const Slot& won = slots_[static_cast<std::size_t>(result.winner)];
  const auto path = won.planner->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  for (unsigned k = 0; k < path->getStateCount(); ++k) {
    result.path.push_back(ToJoints(path->getState(k)));
  }
  return result;
}

}  // namespace activedoor::planning
