// One scenario run in lock-step: the deployment's components (the scenario's world, the hal on
// an in-process CAN bus, the door stack) on a simulated clock in this process. Used by
// `activedoor sim` and by the scenario tests.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/runtime/registry.h"
#include "activedoor/runtime/result.h"
#include "activedoor/sim/runner/expectations.h"
#include "activedoor/sim/runner/run_trace.h"

namespace activedoor::tools {

inline constexpr const char* kSimLockstepDeployment =
    ACTIVEDOOR_SOURCE_DIR "/deployment/sim_1dof_lockstep.yaml";

struct LockstepRunOptions {
  std::string scenario;  // YAML file
  std::string deployment = kSimLockstepDeployment;
  std::string run_dir;        // empty: no run folder
  bool record_topics = true;  // topics.txt in the run folder
  // Parameter overrides "component.parameter" -> value, e.g. "impedance_control.scheme".
  std::vector<std::pair<std::string, std::string>> parameters;
  // Called once per simulated second with the newest trace sample.
  std::function<void(const sim::TraceSample&)> progress;
};

// The outcome of one scenario run, lock-step or real time.
struct ScenarioRun {
  std::string scenario_name;
  std::vector<sim::ExpectationResult> results;
  sim::RunTrace trace;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  bool passed() const;
};

// Errors: a bad deployment, scenario or parameter (the message names file:line and why).
runtime::Expected<ScenarioRun> RunScenarioLockstep(const LockstepRunOptions& options,
                                                   const runtime::ComponentRegistry& registry);

}  // namespace activedoor::tools

namespace activedoor::tools {

struct HilRunOptions {
  std::string scenario;
  std::string run_dir;
  // The CAN interface of the world's process (its sim.scenario and a hal beside it); empty:
  // what the world's deployment says. The ECU processes use their own deployments'.
  std::string interface;
  int domain = 42;
  // Real time: today's wall-clock run. Otherwise every process follows the world's simulated
  // clock (runtime/clock_sync.h), so the result does not depend on the host's load.
  bool realtime = false;
  // [s] before the scenario's time 0; default 5 s of discovery and settling in real time, none
  // on the simulated clock (discovery completes before its time 0), as in lock-step.
  std::optional<double> start_delay;
  // The door's ECUs, each its own process (`activedoor launch`), and the world's deployment.
  std::vector<std::string> ecu_deployments = {ACTIVEDOOR_SOURCE_DIR "/deployment/door_hal_ecu.yaml",
                                              ACTIVEDOOR_SOURCE_DIR
                                              "/deployment/door_control_ecu.yaml"};
  std::string world_deployment = ACTIVEDOOR_SOURCE_DIR "/deployment/sim_1dof_hil_world.yaml";
};

// The scenario with every ECU deployment as its own process over DDS, the simulated door ECUs
// and the world in this process, all on the (v)CAN interface; on the world's simulated clock,
// or in real time. The ECU processes' output goes to <run_dir>/<ecu>.log.
runtime::Expected<ScenarioRun> RunScenarioHil(const HilRunOptions& options,
                                              const runtime::ComponentRegistry& registry);

}  // namespace activedoor::tools
