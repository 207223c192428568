// Path planning of the two-link door among four spheres (thesis 3.2.3.4, Tab. 3.3: Scenario 4)
// and with every sphere replaced by a pillar of 100 spheres (3.2.3.5, Tab. 3.4: 400 obstacles).
// Per configuration -- each planner of the portfolio alone, the portfolio racing all of them
// every run, and the adaptive portfolio (the two with the most wins after five exploration
// runs) -- `runs` queries from closed to the scenario's goal, in one process, one after the
// other: min, max, sigma, mean, p99 of the time of PathPlanner::Plan (validation, race,
// simplification, trajectory) and of the simplified path's joint-space length, and how many runs
// failed within the budget. The thesis' SamPP figures go beside (its best single planner,
// RRT-vis; its length unit NORM is not ours, so lengths are ours only). Targets are printed
// with what this host gives; nothing is asserted.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "activedoor/planning/path_planner.h"
#include "door_scene.h"

namespace {

using namespace activedoor::planning;
namespace collision = activedoor::collision;

struct Stats {
  double min = 0, max = 0, mean = 0, sigma = 0, p99 = 0;
};

Stats Summarize(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double sq = 0.0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.sigma = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  // Nearest-rank p99: with fewer than 100 runs it is the maximum.
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size())));
  s.p99 = v[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

struct Row {
  std::string name;
  Stats time_ms;
  Stats length;
  int failures = 0;
  std::string wins;
};

Row Run(const std::string& name, const testing::DoorScene& scene,
        const std::vector<collision::Obstacle>& obstacles, std::vector<PlannerSpec> specs,
        PortfolioParams portfolio, int runs, double budget) {
  PlanningParams params = DefaultPlanningParams(scene.type);
  params.portfolio = portfolio;
  auto planner = PathPlanner::Create(scene.links, params, specs);
  if (!planner) {
    std::fprintf(stderr, "%s\n", planner.message().c_str());
    std::exit(1);
  }
  if (auto s = (*planner)->SetObstacles(obstacles); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    std::exit(1);
  }
  PlanRequest request;
  request.start = scene.start;
  request.goal = scene.goal;
  request.plan_budget = budget;
  request.simplify_budget = 0.001;
  Row row;
  row.name = name;
  std::vector<double> times, lengths;
  std::vector<int> wins(specs.size(), 0);
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto plan = (*planner)->Plan(request);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!plan) {
      ++row.failures;
      continue;
    }
    times.push_back(ms);
    lengths.push_back(plan->length);
    ++wins[static_cast<std::size_t>(plan->portfolio.winner)];
  }
  row.time_ms = Summarize(times);
  row.length = Summarize(lengths);
  if (specs.size() > 1) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (wins[i] > 0) row.wins += specs[i].name + " " + std::to_string(wins[i]) + " ";
    }
  }
  return row;
}

void PrintRows(const std::vector<Row>& rows) {
  std::printf("  %-22s %8s %8s %8s %8s %8s | %6s %6s %6s %6s | %s\n", "planner", "min", "max",
              "sigma", "mean", "p99", "L min", "L max", "L sig", "L mean", "fail");
  for (const Row& r : rows) {
    std::printf("  %-22s %8.2f %8.2f %8.2f %8.2f %8.2f | %6.3f %6.3f %6.3f %6.3f | %d %s\n",
                r.name.c_str(), r.time_ms.min, r.time_ms.max, r.time_ms.sigma, r.time_ms.mean,
                r.time_ms.p99, r.length.min, r.length.max, r.length.sigma, r.length.mean,
                r.failures, r.wins.empty() ? "" : ("wins: " + r.wins).c_str());
  }
}

void Scene(const char* title, const testing::DoorScene& scene,
           const std::vector<collision::Obstacle>& obstacles, int runs, double budget,
           double target_p99_ms, double thesis_mean_ms, double thesis_max_ms) {
  std::printf("\n%s: %zu obstacles, %d runs each, budget %.2f s per query\n", title,
              obstacles.size(), runs, budget);
  std::printf(
      "  time [ms] of Plan (race + 1 ms simplification + trajectory); L: joint-space "
      "length [rad]\n");
  std::vector<Row> rows;
  double best_single_max = 1e300;
  std::string best_single;
  for (const PlannerSpec& spec : DefaultPlanners()) {
    rows.push_back(
        Run(spec.name + " alone", scene, obstacles, {spec}, PortfolioParams{}, runs, budget));
    if (rows.back().failures == 0 && rows.back().time_ms.max < best_single_max) {
      best_single_max = rows.back().time_ms.max;
      best_single = spec.name;
    }
  }
  PortfolioParams all;
  all.keep_fastest = DefaultPlanners().size();
  rows.push_back(Run("portfolio, all 5", scene, obstacles, DefaultPlanners(), all, runs, budget));
  const Row full = rows.back();
  rows.push_back(Run("portfolio, adaptive k=2", scene, obstacles, DefaultPlanners(),
                     PortfolioParams{}, runs, budget));
  const Row adaptive = rows.back();
  PrintRows(rows);
  std::printf("  thesis SamPP (RRT-vis, its best): mean %.0f ms, max %.0f ms\n", thesis_mean_ms,
              thesis_max_ms);
  for (const Row* p : {&full, &adaptive}) {
    std::printf(
        "  target p99 <= %.0f ms: %s p99 %.2f ms -> %s;  worst case vs best single "
        "(%s, max %.2f ms): %.2f ms, ratio %.2f -> %s\n",
        target_p99_ms, p->name.c_str(), p->time_ms.p99,
        p->failures == 0 && p->time_ms.p99 <= target_p99_ms ? "met" : "MISSED", best_single.c_str(),
        best_single_max, p->time_ms.max, p->time_ms.max / best_single_max,
        p->failures == 0 && p->time_ms.max <= best_single_max ? "met" : "MISSED");
  }
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20;
  double budget = 1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--budget") == 0) budget = std::atof(argv[i + 1]);
  }
  if (runs < 1 || !(budget > 0.0)) {
    std::fprintf(stderr, "usage: planning_bench [--runs n >= 1] [--budget seconds > 0]\n");
    return 2;
  }
  const testing::DoorScene scene =
      testing::LoadDoorScene(ACTIVEDOOR_SCENARIOS_DIR "/tld_s4_four_spheres.yaml");
  std::printf(
      "planning_bench: two-link door, closed (%.2f, %.2f) -> (%.2f, %.2f), safety margin "
      "%.3f m\n",
      scene.start(0), scene.start(1), scene.goal(0), scene.goal(1),
      DefaultPlanningParams(scene.type).safety_margin);
  Scene("Scenario 4 (Tab. 3.3)", scene, scene.obstacles, runs, budget, 2.0, 9.0, 19.0);
  Scene("Scenario 4, 400 obstacles (Tab. 3.4)", scene,
        testing::PillarsOfSpheres(scene.obstacles, 100), runs, budget, 10.0, 42.0, 117.0);
  return 0;
}
