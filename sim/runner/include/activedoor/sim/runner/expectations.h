// Checks a scenario's expectations against the trace of its run.
#pragma once

#include <string>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/runner/run_trace.h"
#include "activedoor/sim/scenarios/scenario.h"

namespace activedoor::sim {

struct ExpectationResult {
  std::string expectation;  // what was expected, e.g. "final_angle in [0.40, 0.58] rad"
  std::string measured;     // what the run gave, e.g. "0.551 rad at t = 8.000 s"
  bool passed = false;
};

// How long after the true phi_obs changes the door may still move on the value before [s]:
// the chain from an obstacle to the command. The world's ground truth (the trace's phi_obs)
// refreshes a moving obstacle's phi_obs 100 ms after its last refresh (kPhiObsRefresh); the
// door's own collision_state (perception.collision, from the sensed obstacle_set) goes out
// every 10 ms (kCollisionStatePeriod, its `period`), and the stack acts on it in its next
// control cycle (kControlCycle: one estimate, one command per 1 ms step in lock-step; a slower
// run adds the difference of its step). Static obstacles never change the true phi_obs, so the
// delay matters only for moving ones. The values are those of sim.scenario
// (scenario_world.cc) and of the lock-step deployment.
inline constexpr double kPhiObsRefresh = 0.100;
inline constexpr double kCollisionStatePeriod = 0.010;
inline constexpr double kControlCycle = 0.001;
inline constexpr double kPhiObsReactionDelay =
    kPhiObsRefresh + kCollisionStatePeriod + kControlCycle;  // 0.111 s

// Errors: a door type whose run this trace cannot describe (it holds one swing-door angle per
// step; two-DOF doors and their final_joints are not simulated by this runner).
runtime::Expected<std::vector<ExpectationResult>> Evaluate(const Scenario& scenario,
                                                           const RunTrace& trace);

// The closing speed [rad/s, > 0] of the first latching, if the door latched while closing.
bool LatchingSpeed(const RunTrace& trace, double& speed, double& t);

}  // namespace activedoor::sim
