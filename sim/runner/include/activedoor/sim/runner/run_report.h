// The run folder of a scenario: trace.csv, summary.md (expectations with their measured
// values) and PNG plots of angle, velocity, torques, user force and mode over time.
#pragma once

#include <string>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/runner/expectations.h"
#include "activedoor/sim/runner/run_trace.h"
#include "activedoor/sim/scenarios/scenario.h"

namespace activedoor::sim {

struct RunFigures {
  double simulated_s = 0.0;  // [s]
  double wall_s = 0.0;       // [s]
  std::string mode;          // how the run ran: lock-step, or --hil on which clock
};

// Writes everything into `dir` (created if missing). Errors name the file that failed.
runtime::Status WriteRunReport(const std::string& dir, const Scenario& scenario,
                               const RunTrace& trace, const std::vector<ExpectationResult>& results,
                               const RunFigures& figures);

// One line per expectation: "PASS|FAIL  expectation: measured".
std::string FormatResults(const std::vector<ExpectationResult>& results);
// One line per contact that began in the run: obstacle, time, the door's speed and the contact
// point's speed into the obstacle, and the largest force until the door left it; "" if none.
std::string FormatContacts(const RunTrace& trace);

}  // namespace activedoor::sim
