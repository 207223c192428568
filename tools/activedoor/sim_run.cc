#include "sim_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/lockstep.h"
#include "activedoor/sim/runner/scenario_world.h"
#include "deployment.h"

namespace activedoor::tools {
namespace {

constexpr const char* kWorldType = "sim.scenario";
// The in-process CAN bus of the lock-step deployment (its can_interface "inproc:door_bus").
constexpr const char* kBusName = "door_bus";

runtime::Status ApplyOverrides(const LockstepRunOptions& options, Deployment& deployment) {
  for (const auto& [key, value] : options.parameters) {
    const std::size_t dot = key.find('.');
    auto it = std::find_if(deployment.components.begin(), deployment.components.end(),
                           [&](const ComponentConfig& c) { return c.name == key.substr(0, dot); });
    if (dot == std::string::npos || it == deployment.components.end()) {
      return runtime::Error{"parameter override " + key + "=" + value +
                            ": expected <component>.<parameter> with a component of " +
                            deployment.path};
    }
    it->parameters[key.substr(dot + 1)] = value;
    it->parameter_where[key.substr(dot + 1)] = "override " + key;
  }
  return {};
}

}  // namespace

bool ScenarioRun::passed() const {
  return std::all_of(results.begin(), results.end(),
                     [](const sim::ExpectationResult& r) { return r.passed; });
}

runtime::Expected<ScenarioRun> RunScenarioLockstep(const LockstepRunOptions& options,
                                                   const runtime::ComponentRegistry& registry) {
  auto deployment = LoadDeployment(options.deployment, registry);
  if (!deployment) return runtime::Error{deployment.message()};
  auto world_config = std::find_if(deployment->components.begin(), deployment->components.end(),
                                   [](const ComponentConfig& c) { return c.type == kWorldType; });
  if (world_config == deployment->components.end()) {
    return runtime::Error{options.deployment + ": no component of type " + kWorldType +
                          " (the scenario's world)"};
  }
  world_config->parameters["scenario"] = std::filesystem::absolute(options.scenario).string();
  world_config->parameters["run_dir"] = options.run_dir;
  world_config->parameter_where["scenario"] = "the scenario argument";
  world_config->parameter_where["run_dir"] = "the run folder argument";
  if (runtime::Status s = ApplyOverrides(options, *deployment); !s)
    return runtime::Error{s.message()};

  can::InProcessBus bus;
  hal::ScopedInProcessBus registration(kBusName, bus);
  runtime::LockstepLoop loop;
  runtime::LockstepTransport transport(loop);
  std::ofstream topics;
  if (!options.run_dir.empty() && options.record_topics) {
    std::filesystem::create_directories(options.run_dir);
    topics.open(options.run_dir + "/topics.txt");
    if (!topics) return runtime::Error{options.run_dir + "/topics.txt: cannot write"};
    transport.set_tap([&](const runtime::TopicSpec& writer, const void* sample) {
      topics << "--- " << writer.topic << " from " << writer.owner << " at "
             << loop.clock().Now().count() << " ns\n";
      writer.type->print(topics, sample, 2);
    });
  }
  runtime::Executor executor(loop, transport, deployment->qos, deployment->ecu);
  if (runtime::Status s = AddComponents(*deployment, registry, executor); !s) {
    return runtime::Error{s.message()};
  }
  auto* world = dynamic_cast<sim::ScenarioWorld*>(executor.Find(world_config->name));
  if (runtime::Status s = executor.ActivateAll(); !s) return runtime::Error{s.message()};

  ScenarioRun run;
  run.scenario_name = world->scenario().name;
  const double duration = world->scenario().duration;
  const auto wall_start = std::chrono::steady_clock::now();
  constexpr double kProgressPeriod = 1.0;  // [s] simulated
  for (double t = 0.0; t < duration - 1e-9; t += kProgressPeriod) {
    const double chunk = std::min(kProgressPeriod, duration - t);
    loop.RunFor(
        std::chrono::duration_cast<runtime::Duration>(std::chrono::duration<double>(chunk)));
    if (options.progress && !world->trace().samples.empty()) {
      options.progress(world->trace().samples.back());
    }
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  run.simulated_s = duration;
  world->set_wall_time(run.wall_s, "lock-step");
  executor.DeactivateAll();
  run.results = world->results();
  run.trace = world->trace();
  executor.ShutdownAll();
  return run;
}

}  // namespace activedoor::tools
