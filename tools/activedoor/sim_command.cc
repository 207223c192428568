#include "sim_command.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/lockstep.h"
#include "activedoor/sim/runner/run_report.h"
#include "activedoor/sim/runner/scenario_world.h"
#include "deployment.h"

namespace activedoor::tools {
namespace {

constexpr const char* kUsage =
    "usage: activedoor sim <scenario.yaml> [--out DIR] [--deployment FILE] [--quiet]\n";
constexpr const char* kWorldType = "sim.scenario";
// The in-process CAN bus of the lock-step deployment (its can_interface "inproc:door_bus").
constexpr const char* kBusName = "door_bus";

struct SimArgs {
  std::string scenario;
  std::string out;
  std::string deployment = ACTIVEDOOR_SOURCE_DIR "/deployment/sim_1dof_lockstep.yaml";
  bool quiet = false;
};

std::optional<SimArgs> Parse(const std::vector<std::string>& args, std::ostream& err) {
  SimArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= args.size()) {
        err << "activedoor sim: " << s << " needs a value\n" << kUsage;
        return false;
      }
      into = args[++i];
      return true;
    };
    if (s == "--out") {
      if (!value(a.out)) return std::nullopt;
    } else if (s == "--deployment") {
      if (!value(a.deployment)) return std::nullopt;
    } else if (s == "--quiet") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      err << "activedoor sim: unknown option " << s << "\n" << kUsage;
      return std::nullopt;
    } else if (a.scenario.empty()) {
      a.scenario = s;
    } else {
      err << "activedoor sim: one scenario at a time (got " << a.scenario << " and " << s
          << ")\n";
      return std::nullopt;
    }
  }
  if (a.scenario.empty()) {
    err << kUsage;
    return std::nullopt;
  }
  return a;
}

std::string DefaultRunDir(const std::string& scenario) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream name;
  name << "runs/" << std::filesystem::path(scenario).stem().string() << "-"
       << std::put_time(&tm, "%Y%m%d-%H%M%S");
  return name.str();
}

}  // namespace

int SimCommand(const std::vector<std::string>& argv, const runtime::ComponentRegistry& registry,
               std::ostream& out, std::ostream& err) {
  const std::optional<SimArgs> args = Parse(argv, err);
  if (!args) return 2;
  auto deployment = LoadDeployment(args->deployment, registry);
  if (!deployment) {
    err << "activedoor sim: " << deployment.message() << "\n";
    return 2;
  }
  const std::string run_dir = args->out.empty() ? DefaultRunDir(args->scenario) : args->out;
  ComponentConfig* world_config = nullptr;
  for (ComponentConfig& c : deployment->components) {
    if (c.type == kWorldType) world_config = &c;
  }
  if (world_config == nullptr) {
    err << "activedoor sim: " << args->deployment << ": no component of type " << kWorldType
        << " (the scenario's world)\n";
    return 2;
  }
  world_config->parameters["scenario"] = std::filesystem::absolute(args->scenario).string();
  world_config->parameters["run_dir"] = run_dir;
  world_config->parameter_where["scenario"] = "activedoor sim <scenario>";
  world_config->parameter_where["run_dir"] = "activedoor sim --out";

  can::InProcessBus bus;
  hal::ScopedInProcessBus registration(kBusName, bus);
  runtime::LockstepLoop loop;
  runtime::LockstepTransport transport(loop);
  std::filesystem::create_directories(run_dir);
  std::ofstream topics(run_dir + "/topics.txt");
  transport.set_tap([&](const runtime::TopicSpec& writer, const void* sample) {
    topics << "--- " << writer.topic << " from " << writer.owner << " at "
           << loop.clock().Now().count() << " ns\n";
    writer.type->print(topics, sample, 2);
  });
  runtime::Executor executor(loop, transport, deployment->qos, deployment->ecu);
  for (std::size_t i = 0; i < deployment->components.size(); ++i) {
    const ComponentConfig& c = deployment->components[i];
    auto component = registry.Find(c.type)->create(
        executor.MakeContext(c.name, c.door, c.remap, deployment->seed + i));
    if (runtime::Status s = CheckParameters(c, *component); !s) {
      err << "activedoor sim: " << s.message() << "\n";
      return 2;
    }
    if (runtime::Status s = executor.Add(std::move(component), c.parameters); !s) {
      err << "activedoor sim: " << c.where << ": " << s.message() << "\n";
      return 2;
    }
  }
  auto* world = dynamic_cast<sim::ScenarioWorld*>(executor.Find(world_config->name));
  if (runtime::Status s = executor.ActivateAll(); !s) {
    err << "activedoor sim: " << s.message() << "\n";
    return 2;
  }

  const sim::Scenario& scenario = world->scenario();
  out << "activedoor sim: " << scenario.name << " (" << scenario.file << "), "
      << scenario.duration << " s in lock-step\n";
  const auto wall_start = std::chrono::steady_clock::now();
  constexpr double kProgressPeriod = 1.0;  // [s] simulated
  for (double t = 0.0; t < scenario.duration - 1e-9; t += kProgressPeriod) {
    const double chunk = std::min(kProgressPeriod, scenario.duration - t);
    loop.RunFor(std::chrono::duration_cast<runtime::Duration>(std::chrono::duration<double>(chunk)));
    if (!args->quiet && !world->trace().samples.empty()) {
      const sim::TraceSample& s = world->trace().samples.back();
      out << "  t " << std::fixed << std::setprecision(1) << s.t << " s  angle "
          << std::setprecision(3) << s.angle << " rad  speed " << s.velocity << " rad/s  mode "
          << sim::ModeName(s.mode) << "\n"
          << std::defaultfloat << std::flush;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  world->set_wall_time(wall, "lock-step");
  executor.DeactivateAll();
  const std::vector<sim::ExpectationResult> results = world->results();
  executor.ShutdownAll();

  out << sim::FormatResults(results);
  bool passed = true;
  for (const sim::ExpectationResult& r : results) passed = passed && r.passed;
  out << (passed ? "PASS" : "FAIL") << ": " << scenario.name << ", " << scenario.duration
      << " s simulated in " << wall << " s (" << (wall > 0 ? scenario.duration / wall : 0.0)
      << "x real time)\nreport: " << run_dir << "/summary.md\n";
  return passed ? 0 : 1;
}

}  // namespace activedoor::tools
