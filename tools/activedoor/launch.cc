#include "launch.h"

#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <thread>

#include "activedoor/runtime/clock_sync.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/lockstep.h"
#include "activedoor/runtime/realtime_loop.h"
#include "deployment.h"
#include "deployment_buses.h"

namespace activedoor::tools {
namespace {

using runtime::Status;

// Blocks SIGINT and SIGTERM in this thread and every thread started after it (DDS threads
// inherit the mask), so that only a StopWaiter receives them.
sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

// Calls `stop` from its own thread when a stop signal arrives; when destroyed first (the run
// ended by itself), it wakes and ends that thread.
class StopWaiter {
 public:
  StopWaiter(sigset_t signals, std::function<void()> stop)
      : thread_([signals, stop = std::move(stop)] {
          int signal = 0;
          sigwait(&signals, &signal);
          stop();
        }) {}
  ~StopWaiter() {
    pthread_kill(thread_.native_handle(), SIGTERM);
    thread_.join();
  }
  StopWaiter(const StopWaiter&) = delete;
  StopWaiter& operator=(const StopWaiter&) = delete;

 private:
  std::thread thread_;
};

// The deployment's components, configured and activated.
Status StartComponents(const Deployment& d, const runtime::ComponentRegistry& registry,
                       runtime::Executor& executor) {
  if (Status s = AddComponents(d, registry, executor); !s) return s;
  return executor.ActivateAll();
}

int RunLockstep(const Deployment& d, const runtime::ComponentRegistry& registry, std::ostream& out,
                std::ostream& err) {
  DeploymentBuses buses(d);
  runtime::LockstepLoop loop;
  runtime::LockstepTransport transport(loop);
  std::map<std::string, std::uint64_t> samples;
  transport.set_tap([&](const runtime::TopicSpec& w, const void*) { ++samples[w.topic]; });
  runtime::Executor executor(loop, transport, d.qos, d.ecu);
  if (Status s = StartComponents(d, registry, executor); !s) {
    err << "activedoor launch: " << s.message() << "\n";
    return 1;
  }
  const double duration = d.duration_s.value_or(10.0);
  const auto wall_start = std::chrono::steady_clock::now();
  loop.RunFor(
      std::chrono::duration_cast<runtime::Duration>(std::chrono::duration<double>(duration)));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  executor.ShutdownAll();
  out << "lock-step run of " << d.ecu << ": " << duration << " s simulated in " << wall
      << " s wall (" << (wall > 0 ? duration / wall : 0) << "x real time), " << loop.tasks_run()
      << " events\n";
  for (const auto& [topic, n] : samples) out << "  " << topic << ": " << n << " samples\n";
  return 0;
}

int RunRealtime(const Deployment& d, const runtime::ComponentRegistry& registry, std::ostream& out,
                std::ostream& err) {
  const sigset_t stop_signals = BlockStopSignals();

  DeploymentBuses buses(d);
  auto transport = runtime::CreateFastDdsTransport(
      {.domain_id = d.domain, .participant_name = d.ecu, .shared_memory = d.shared_memory});
  if (!transport) {
    err << "activedoor launch: " << transport.message() << "\n";
    return 1;
  }
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, d.qos, d.ecu);
  if (Status s = StartComponents(d, registry, executor); !s) {
    err << "activedoor launch: " << s.message() << "\n";
    return 1;
  }
  out << "launched " << d.ecu << " on domain " << d.domain << ": ";
  for (const auto& c : executor.components()) out << c->name() << " ";
  out << "\n" << std::flush;

  {
    StopWaiter waiter(stop_signals, [&] { loop.Stop(); });
    loop.Run(d.duration_s ? std::chrono::duration_cast<runtime::Duration>(
                                std::chrono::duration<double>(*d.duration_s))
                          : runtime::Duration::max());
  }
  executor.ShutdownAll();
  out << "stopped " << d.ecu << "\n";
  return 0;
}

// An ECU on the world's simulated clock: its components run when the world's ticks say, over
// real Fast DDS (and, for the hal, real SocketCAN). Ends when the world finishes the run.
int RunSimulatedClock(const Deployment& d, const runtime::ComponentRegistry& registry,
                      std::ostream& out, std::ostream& err) {
  const sigset_t stop_signals = BlockStopSignals();

  DeploymentBuses buses(d);
  runtime::SharedClockLoop loop;
  auto inner =
      runtime::CreateFastDdsTransport({.domain_id = d.domain,
                                       .participant_name = d.ecu,
                                       .source_clock = &loop.clock(),
                                       .participant_lease = runtime::kSimulatedClockLease});
  if (!inner) {
    err << "activedoor launch: " << inner.message() << "\n";
    return 1;
  }
  runtime::ClockedTransport transport(**inner, loop);
  runtime::Executor executor(loop, transport, d.qos, d.ecu);
  if (Status s = StartComponents(d, registry, executor); !s) {
    err << "activedoor launch: " << s.message() << "\n";
    return 1;
  }
  auto follower = runtime::ClockFollower::Create(loop, **inner, d.ecu, d.door);
  if (!follower) {
    err << "activedoor launch: " << follower.message() << "\n";
    return 1;
  }
  out << "launched " << d.ecu << " on domain " << d.domain
      << ", on the simulated clock of the world (DDS deadlines and liveliness leases off): ";
  for (const auto& c : executor.components()) out << c->name() << " ";
  out << "\n" << std::flush;

  Status s;
  {
    StopWaiter waiter(stop_signals, [&] { (*follower)->Stop(); });
    // The world steps at least once a second of wall time unless it is gone or stopped.
    s = (*follower)->Run(std::chrono::seconds(60));
  }
  executor.ShutdownAll();
  if (!s) {
    err << "activedoor launch: " << d.ecu << ": " << s.message() << "\n";
    return 1;
  }
  out << "stopped " << d.ecu << " at simulated t = " << runtime::ToSeconds(loop.clock().Now())
      << " s\n";
  return 0;
}

}  // namespace

int LaunchCommand(const std::vector<std::string>& args, const runtime::ComponentRegistry& registry,
                  std::ostream& out, std::ostream& err) {
  const char* usage =
      "usage: activedoor launch <deployment.yaml> [--domain N] [--duration S] "
      "[--clock realtime|simulated]\n";
  std::string path;
  std::optional<int> domain;
  std::optional<ClockMode> clock;
  std::optional<double> duration;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    try {
      if (a == "--domain" && i + 1 < args.size())
        domain = std::stoi(args[++i]);
      else if (a == "--duration" && i + 1 < args.size())
        duration = std::stod(args[++i]);
      else if (a == "--clock" && i + 1 < args.size() && args[i + 1] == "realtime" && ++i)
        clock = ClockMode::kRealtime;
      else if (a == "--clock" && i + 1 < args.size() && args[i + 1] == "simulated" && ++i)
        clock = ClockMode::kSimulated;
      else if (!a.empty() && a[0] != '-' && path.empty())
        path = a;
      else
        throw std::invalid_argument(a);
    } catch (const std::exception&) {
      err << "activedoor launch: bad argument '" << a << "'\n" << usage;
      return 2;
    }
  }
  if (path.empty()) {
    err << usage;
    return 2;
  }
  auto deployment = LoadDeployment(path, registry);
  if (!deployment) {
    err << "activedoor launch: " << deployment.message() << "\n";
    return 1;
  }
  if (!domain) {
    if (const char* env = std::getenv("ACTIVEDOOR_DOMAIN")) {
      try {
        domain = std::stoi(env);
      } catch (const std::exception&) {
        err << "activedoor launch: ACTIVEDOOR_DOMAIN='" << env << "' is not an integer\n";
        return 2;
      }
    }
  }
  if (duration && !(*duration > 0)) {
    err << "activedoor launch: --duration " << *duration << ": expected seconds > 0\n";
    return 2;
  }
  if (domain) {
    if (*domain < 0 || *domain > 232) {
      err << "activedoor launch: --domain " << *domain << ": expected an integer in [0, 232]\n";
      return 2;
    }
    deployment->domain = *domain;
  }
  if (duration) deployment->duration_s = *duration;
  if (clock) deployment->clock = *clock;
  if (deployment->binding == Binding::kLockstep) {
    if (clock == ClockMode::kRealtime) {
      err << "activedoor launch: --clock realtime: " << path
          << " has a lockstep binding, which runs on its own simulated clock\n";
      return 2;
    }
    return RunLockstep(*deployment, registry, out, err);
  }
  return deployment->clock == ClockMode::kSimulated
             ? RunSimulatedClock(*deployment, registry, out, err)
             : RunRealtime(*deployment, registry, out, err);
}

}  // namespace activedoor::tools
