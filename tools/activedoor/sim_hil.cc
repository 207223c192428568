#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "activedoor/runtime/clock_sync.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/realtime_loop.h"
#include "activedoor/sim/runner/scenario_world.h"
#include "deployment.h"
#include "deployment_buses.h"
#include "sim_run.h"

extern char** environ;

namespace activedoor::tools {
namespace {

// Discovery and settling of real-time ECUs before the scenario's time 0.
constexpr double kRealtimeStartDelay = 5.0;

// One `activedoor launch <deployment>` child process, stopped (SIGTERM) when destroyed.
class EcuProcess {
 public:
  static runtime::Expected<EcuProcess> Start(const std::string& deployment, int domain,
                                             const std::vector<std::string>& extra_args,
                                             const std::string& log) {
    std::vector<std::string> args = {"/proc/self/exe", "launch", deployment, "--domain",
                                     std::to_string(domain)};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return runtime::Error{"cannot start the ECU process for " + deployment};
    return EcuProcess(pid);
  }
  EcuProcess(EcuProcess&& other) noexcept : pid_(std::exchange(other.pid_, 0)) {}
  EcuProcess& operator=(EcuProcess&&) = delete;
  EcuProcess(const EcuProcess&) = delete;
  EcuProcess& operator=(const EcuProcess&) = delete;
  ~EcuProcess() { (void)Stop(); }

  // Stops the process; its exit status, or -1 if it died of a signal other than ours.
  int Stop() {
    if (pid_ <= 0) return status_;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = 0;
    status_ = WIFEXITED(status)                                      ? WEXITSTATUS(status)
              : (WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) ? 0
                                                                     : -1;
    return status_;
  }
  // Waits up to `limit` for the process to exit by itself, then stops it; its exit status.
  int Wait(std::chrono::milliseconds limit) {
    const auto give_up = std::chrono::steady_clock::now() + limit;
    while (Running() && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return Stop();
  }
  bool Running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    pid_ = 0;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return false;
  }

 private:
  explicit EcuProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = 0;
  int status_ = 0;
};

// The world's deployment with the run's scenario, run folder, start delay and CAN interface.
runtime::Expected<Deployment> WorldDeployment(const HilRunOptions& options, double start_delay,
                                              const runtime::ComponentRegistry& registry) {
  auto deployment = LoadDeployment(options.world_deployment, registry);
  if (!deployment) return runtime::Error{deployment.message()};
  // The world first; a hal may share its process (and an in-process bus) for a live door.
  if (deployment->components.empty() || deployment->components[0].type != "sim.scenario") {
    return runtime::Error{options.world_deployment +
                          ": expected sim.scenario as its first component"};
  }
  ComponentConfig& world_config = deployment->components[0];
  world_config.parameters["scenario"] = std::filesystem::absolute(options.scenario).string();
  world_config.parameters["run_dir"] = options.run_dir;
  world_config.parameters["start_delay"] = std::to_string(start_delay);
  for (const char* key : {"scenario", "run_dir", "start_delay"}) {
    world_config.parameter_where[key] = "activedoor sim --hil";
  }
  if (!options.interface.empty()) {  // --interface: every CAN user of the world's process
    for (ComponentConfig& c : deployment->components) {
      if (c.type != "sim.scenario" && c.type != "hal.door_hal") continue;
      c.parameters["can_interface"] = options.interface;
      c.parameter_where["can_interface"] = "activedoor sim --hil --interface";
    }
  }
  deployment->domain = options.domain;
  return deployment;
}

std::string WorldInterface(const Deployment& d) {
  auto it = d.components[0].parameters.find("can_interface");
  return it == d.components[0].parameters.end() ? "the default interface" : it->second;
}

runtime::Expected<std::vector<EcuProcess>> StartEcus(const HilRunOptions& options,
                                                     const std::vector<std::string>& extra_args) {
  std::vector<EcuProcess> ecus;
  for (const std::string& ecu : options.ecu_deployments) {
    const std::string log =
        options.run_dir + "/" + std::filesystem::path(ecu).stem().string() + ".log";
    auto process = EcuProcess::Start(ecu, options.domain, extra_args, log);
    if (!process) return runtime::Error{process.message()};
    ecus.push_back(std::move(*process));
  }
  return ecus;
}

bool AllRunning(std::vector<EcuProcess>& ecus) {
  for (EcuProcess& ecu : ecus) {
    if (!ecu.Running()) return false;
  }
  return true;
}

ScenarioRun Collect(runtime::Executor& executor, sim::ScenarioWorld& world, double wall_s,
                    double simulated_s, std::string mode) {
  ScenarioRun run;
  run.scenario_name = world.scenario().name;
  run.wall_s = wall_s;
  run.simulated_s = simulated_s;
  world.set_wall_time(wall_s, std::move(mode));
  executor.DeactivateAll();
  run.results = world.results();
  run.trace = world.trace();
  executor.ShutdownAll();
  return run;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

runtime::Expected<ScenarioRun> RunRealtime(const HilRunOptions& options,
                                           const runtime::ComponentRegistry& registry) {
  const double start_delay = options.start_delay.value_or(kRealtimeStartDelay);
  auto deployment = WorldDeployment(options, start_delay, registry);
  if (!deployment) return runtime::Error{deployment.message()};
  DeploymentBuses buses(*deployment);
  auto transport = runtime::CreateFastDdsTransport({.domain_id = deployment->domain,
                                                    .participant_name = deployment->ecu,
                                                    .shared_memory = deployment->shared_memory});
  if (!transport) return runtime::Error{transport.message()};
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, deployment->qos, deployment->ecu);
  if (runtime::Status s = AddComponents(*deployment, registry, executor); !s) {
    return runtime::Error{s.message()};
  }
  auto* world = dynamic_cast<sim::ScenarioWorld*>(executor.Find(deployment->components[0].name));
  const double duration = world->scenario().duration;

  // The ECUs outlive the world by a margin, so none of them stops while the scenario runs.
  auto ecus = StartEcus(
      options, {"--clock", "realtime", "--duration", std::to_string(start_delay + duration + 5.0)});
  if (!ecus) return runtime::Error{ecus.message()};
  if (runtime::Status s = executor.ActivateAll(); !s) return runtime::Error{s.message()};

  const auto wall_start = std::chrono::steady_clock::now();
  loop.Run(std::chrono::duration_cast<runtime::Duration>(
      std::chrono::duration<double>(start_delay + duration)));
  // The wall time of the scenario itself, without the settling before its time 0.
  const double wall = SecondsSince(wall_start) - start_delay;
  if (!AllRunning(*ecus)) {
    executor.ShutdownAll();
    return runtime::Error{"an ECU process stopped during the run; see its log in " +
                          options.run_dir};
  }
  return Collect(executor, *world, wall, duration,
                 "real time (--hil --realtime), separate ECU processes, CAN on " +
                     WorldInterface(*deployment));
}

runtime::Expected<ScenarioRun> RunSimulatedClock(const HilRunOptions& options,
                                                 const runtime::ComponentRegistry& registry) {
  const double start_delay = options.start_delay.value_or(0.0);
  auto deployment = WorldDeployment(options, start_delay, registry);
  if (!deployment) return runtime::Error{deployment.message()};
  std::vector<std::string> followers;
  for (const std::string& ecu : options.ecu_deployments) {
    auto d = LoadDeployment(ecu, registry);
    if (!d) return runtime::Error{d.message()};
    followers.push_back(d->ecu);
  }
  DeploymentBuses buses(*deployment);
  runtime::SharedClockLoop loop;
  auto inner =
      runtime::CreateFastDdsTransport({.domain_id = deployment->domain,
                                       .participant_name = deployment->ecu,
                                       .source_clock = &loop.clock(),
                                       .participant_lease = runtime::kSimulatedClockLease});
  if (!inner) return runtime::Error{inner.message()};
  runtime::ClockedTransport transport(**inner, loop);
  runtime::Executor executor(loop, transport, deployment->qos, deployment->ecu);
  if (runtime::Status s = AddComponents(*deployment, registry, executor); !s) {
    return runtime::Error{s.message()};
  }
  auto* world = dynamic_cast<sim::ScenarioWorld*>(executor.Find(deployment->components[0].name));
  const double duration = world->scenario().duration;
  auto leader = runtime::ClockLeader::Create(loop, **inner, deployment->door, followers);
  if (!leader) return runtime::Error{leader.message()};

  auto ecus = StartEcus(options, {"--clock", "simulated"});
  if (!ecus) return runtime::Error{ecus.message()};
  auto fail = [&](const std::string& why) {
    executor.ShutdownAll();
    return runtime::Error{why + "; see the ECU logs in " + options.run_dir};
  };
  if (runtime::Status s = executor.ActivateAll(); !s) return runtime::Error{s.message()};
  auto alive = [&] { return AllRunning(*ecus); };
  if (runtime::Status s = (*leader)->WaitForFollowers(std::chrono::seconds(300), alive); !s) {
    return fail(s.message());
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const runtime::Time end = std::chrono::duration_cast<runtime::Duration>(
      std::chrono::duration<double>(start_delay + duration));
  if (runtime::Status s = (*leader)->RunUntil(end, alive); !s) return fail(s.message());
  const double wall = SecondsSince(wall_start);
  (*leader)->Finish();
  for (EcuProcess& ecu : *ecus) {
    if (ecu.Wait(std::chrono::seconds(20)) != 0) return fail("an ECU process failed");
  }
  const runtime::ClockStatistics& stats = (*leader)->statistics();
  return Collect(executor, *world, wall, duration,
                 "simulated clock (--hil), separate ECU processes, CAN on " +
                     WorldInterface(*deployment) + ", " + std::to_string(stats.instants) +
                     " instants");
}

}  // namespace

runtime::Expected<ScenarioRun> RunScenarioHil(const HilRunOptions& options,
                                              const runtime::ComponentRegistry& registry) {
  std::filesystem::create_directories(options.run_dir);
  return options.realtime ? RunRealtime(options, registry) : RunSimulatedClock(options, registry);
}

}  // namespace activedoor::tools
