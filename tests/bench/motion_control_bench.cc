// Cost of motion control per 1 kHz cycle on one core: sampling the reference and computing
// the feedback-linearising PD law with the tracking monitor (every cycle), and the same cycle
// with a replan from the running reference first (when the goal or phi_obs changes). Prints
// median, p99 and max; a benchmark reports, it does not assert.
//
//   motion_control_bench [--cycles N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "activedoor/motion_control/motion_controller.h"
#include "activedoor/motion_control/tracking_error_monitor.h"
#include "activedoor/motion_control/trajectory_planner.h"

namespace {

using namespace activedoor::motion_control;

struct Figures {
  double median_ns, p99_ns, max_ns;
};

// Times `cycles` calls of `cycle` one by one (the clock read, ~20 ns, is included).
Figures Time(int cycles, const std::function<void(int)>& cycle) {
  std::vector<double> ns(static_cast<std::size_t>(cycles));
  for (int i = 0; i < cycles; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    cycle(i);
    const auto t1 = std::chrono::steady_clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))];
  };
  return {at(0.5), at(0.99), ns.back()};
}

void Print(const char* name, const Figures& f) {
  std::printf("%-44s median %6.0f ns  p99 %6.0f ns  max %7.2f us\n", name, f.median_ns, f.p99_ns,
              f.max_ns * 1e-3);
}

volatile double sink = 0.0;  // keeps the results alive

}  // namespace

int main(int argc, char** argv) {
  int cycles = 200000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--cycles") == 0) cycles = std::max(1000, std::atoi(argv[i + 1]));
  }
  const TrajectoryPlanner planner;
  const MotionController controller;
  TrackingErrorMonitor monitor;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> goal(0.05, 1.2);
  std::uniform_real_distribution<double> jitter(-0.003, 0.003);
  constexpr double kDt = 1e-3;

  std::printf("motion control cost per cycle, %d cycles of %.0f ms each, one thread\n", cycles,
              kDt * 1e3);

  // Every cycle: the door 0.35 -> 1.0 -> 0.35 ... (a new plan whenever one has ended, outside
  // the timed part), the door a few mrad off the reference.
  Trajectory traj = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0}).trajectory;
  bool opening = true;
  Print("sample + control law + monitor", Time(cycles, [&](int i) {
          const double t = i * kDt;
          const ReferenceState ref = traj.Sample(t);
          const ControlTorque out = controller.Compute(
              ref, {.position = ref.position + jitter(rng), .velocity = ref.velocity});
          monitor.Update(out.position_error, t);
          sink = sink + out.torque;
          if (t > traj.end_time() + 0.2) {
            opening = !opening;
            traj = planner
                       .Plan({.from = traj.end_state(),
                              .start_time = t,
                              .goal_position = opening ? 1.0 : 0.35})
                       .trajectory;
          }
        }));

  // Every cycle a replan from the running reference to a new goal within a moving phi_obs.
  traj = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0}).trajectory;
  Print("replan + sample + control law + monitor", Time(cycles, [&](int i) {
          const double t = i * kDt;
          const ReferenceState running = traj.Sample(t);
          const PlanResult plan = planner.Plan({.from = {running.position, running.velocity},
                                                .start_time = t,
                                                .goal_position = goal(rng),
                                                .upper_bound = 1.0 + jitter(rng)});
          traj = plan.trajectory;
          const ReferenceState ref = traj.Sample(t);
          const ControlTorque out =
              controller.Compute(ref, {.position = ref.position, .velocity = ref.velocity});
          monitor.Update(out.position_error, t);
          sink = sink + out.torque;
        }));

  Print("latch-approach plan alone", Time(cycles, [&](int) {
          const PlanResult plan = planner.PlanLatchApproach(
              {.from = {goal(rng), 0.3 * jitter(rng) * 100.0}, .goal_position = 0.0}, 0.15);
          sink = sink + plan.trajectory.duration();
        }));
  return 0;
}
