#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/realtime_loop.h"
#include "activedoor/sim/runner/scenario_world.h"
#include "deployment.h"
#include "sim_run.h"

extern char** environ;

namespace activedoor::tools {
namespace {

// One `activedoor launch <deployment>` child process, stopped (SIGTERM) when destroyed.
class EcuProcess {
 public:
  static runtime::Expected<EcuProcess> Start(const std::string& deployment, int domain,
                                             double duration, const std::string& log) {
    const std::string domain_text = std::to_string(domain);
    const std::string duration_text = std::to_string(duration);
    std::vector<std::string> args = {"/proc/self/exe", "launch",     deployment,   "--domain",
                                     domain_text,      "--duration", duration_text};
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

}  // namespace

runtime::Expected<ScenarioRun> RunScenarioHil(const HilRunOptions& options,
                                              const runtime::ComponentRegistry& registry) {
  auto deployment = LoadDeployment(options.world_deployment, registry);
  if (!deployment) return runtime::Error{deployment.message()};
  if (deployment->components.size() != 1 || deployment->components[0].type != "sim.scenario") {
    return runtime::Error{options.world_deployment + ": expected one component, sim.scenario"};
  }
  ComponentConfig& world_config = deployment->components[0];
  world_config.parameters["scenario"] = std::filesystem::absolute(options.scenario).string();
  world_config.parameters["run_dir"] = options.run_dir;
  world_config.parameters["start_delay"] = std::to_string(options.start_delay);
  world_config.parameters["can_interface"] = options.interface;
  for (const char* key : {"scenario", "run_dir", "start_delay", "can_interface"}) {
    world_config.parameter_where[key] = "activedoor sim --hil";
  }
  deployment->domain = options.domain;
  std::filesystem::create_directories(options.run_dir);

  auto transport = runtime::CreateFastDdsTransport({deployment->domain, deployment->ecu});
  if (!transport) return runtime::Error{transport.message()};
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, deployment->qos, deployment->ecu);
  if (runtime::Status s = AddComponents(*deployment, registry, executor); !s) {
    return runtime::Error{s.message()};
  }
  auto* world = dynamic_cast<sim::ScenarioWorld*>(executor.Find(world_config.name));
  const double duration = world->scenario().duration;

  // The ECUs outlive the world by a margin, so none of them stops while the scenario runs.
  std::vector<EcuProcess> ecus;
  for (const std::string& ecu : options.ecu_deployments) {
    const std::string log =
        options.run_dir + "/" + std::filesystem::path(ecu).stem().string() + ".log";
    auto process =
        EcuProcess::Start(ecu, options.domain, options.start_delay + duration + 5.0, log);
    if (!process) return runtime::Error{process.message()};
    ecus.push_back(std::move(*process));
  }
  if (runtime::Status s = executor.ActivateAll(); !s) return runtime::Error{s.message()};

  ScenarioRun run;
  run.scenario_name = world->scenario().name;
  const auto wall_start = std::chrono::steady_clock::now();
  loop.Run(std::chrono::duration_cast<runtime::Duration>(
      std::chrono::duration<double>(options.start_delay + duration)));
  // The wall time of the scenario itself, without the settling before its time 0.
  run.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() -
      options.start_delay;
  run.simulated_s = duration;
  world->set_wall_time(run.wall_s,
                       "real time (--hil), separate ECU processes on " + options.interface);
  for (EcuProcess& ecu : ecus) {
    if (!ecu.Running()) {
      executor.DeactivateAll();
      executor.ShutdownAll();
      return runtime::Error{"an ECU process stopped during the run; see its log in " +
                            options.run_dir};
    }
  }
  executor.DeactivateAll();
  run.results = world->results();
  run.trace = world->trace();
  executor.ShutdownAll();
  return run;
}

}  // namespace activedoor::tools
