// Checks a scenario's expectations against the trace of its run.
#pragma once

#include <string>
#include <vector>

#include "activedoor/sim/runner/run_trace.h"
#include "activedoor/sim/scenarios/scenario.h"

namespace activedoor::sim {

struct ExpectationResult {
  std::string expectation;  // what was expected, e.g. "final_angle in [0.40, 0.58] rad"
  std::string measured;     // what the run gave, e.g. "0.551 rad at t = 8.000 s"
  bool passed = false;
};

std::vector<ExpectationResult> Evaluate(const Scenario& scenario, const RunTrace& trace);

// The closing speed [rad/s, > 0] of the first latching, if the door latched while closing.
bool LatchingSpeed(const RunTrace& trace, double& speed, double& t);

}  // namespace activedoor::sim
