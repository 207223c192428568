#include "sim_command.h"

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "activedoor/sim/runner/run_report.h"
#include "sim_run.h"

namespace activedoor::tools {
namespace {

constexpr const char* kUsage =
    "usage: activedoor sim <scenario.yaml> [--out DIR] [--deployment FILE] "
    "[--set component.parameter=value ...] [--ground-truth-obstacles] [--quiet]\n"
    "       activedoor sim <scenario.yaml> --hil [--realtime] [--ecus a.yaml,b.yaml] "
    "[--world w.yaml] [--interface vcan0|inproc:NAME] [--domain N] [--out DIR]\n";

struct HilArgs {
  bool enabled = false;
  bool realtime = false;  // --realtime: wall clock instead of the world's simulated clock
  std::string interface;  // empty: the world deployment's
  std::optional<int> domain;
  std::vector<std::string> ecus;  // empty: deployment/door_hal_ecu.yaml, door_control_ecu.yaml
  std::string world;              // empty: deployment/sim_1dof_hil_world.yaml
};

std::optional<LockstepRunOptions> Parse(const std::vector<std::string>& args, bool& quiet,
                                        HilArgs& hil, std::ostream& err) {
  LockstepRunOptions o;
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
    std::string v;
    if (s == "--out") {
      if (!value(o.run_dir)) return std::nullopt;
    } else if (s == "--deployment") {
      if (!value(o.deployment)) return std::nullopt;
    } else if (s == "--set") {
      if (!value(v)) return std::nullopt;
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos) {
        err << "activedoor sim: --set " << v << ": expected component.parameter=value\n";
        return std::nullopt;
      }
      o.parameters.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (s == "--ground-truth-obstacles") {
      // Not a sensor: the world adds the true primitives to obstacle_set (source SIMULATION),
      // to compare the door on sensing with the door on ground truth.
      o.parameters.emplace_back("world.ground_truth_obstacles", "true");
    } else if (s == "--hil") {
      hil.enabled = true;
    } else if (s == "--realtime") {
      hil.realtime = true;
    } else if (s == "--ecus") {
      if (!value(v)) return std::nullopt;
      for (std::size_t start = 0; start <= v.size();) {
        const std::size_t comma = std::min(v.find(',', start), v.size());
        if (comma > start) hil.ecus.push_back(v.substr(start, comma - start));
        start = comma + 1;
      }
    } else if (s == "--world") {
      if (!value(hil.world)) return std::nullopt;
    } else if (s == "--interface") {
      if (!value(hil.interface)) return std::nullopt;
    } else if (s == "--domain") {
      if (!value(v)) return std::nullopt;
      char* end = nullptr;
      const long d = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || d < 0 || d > 232) {
        err << "activedoor sim: --domain " << v << ": expected an integer in [0, 232]\n";
        return std::nullopt;
      }
      hil.domain = static_cast<int>(d);
    } else if (s == "--quiet") {
      quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      err << "activedoor sim: unknown option " << s << "\n" << kUsage;
      return std::nullopt;
    } else if (o.scenario.empty()) {
      o.scenario = s;
    } else {
      err << "activedoor sim: one scenario at a time (got " << o.scenario << " and " << s << ")\n";
      return std::nullopt;
    }
  }
  if (o.scenario.empty()) {
    err << kUsage;
    return std::nullopt;
  }
  return o;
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

int Report(runtime::Expected<ScenarioRun> run, const std::string& run_dir, std::ostream& out,
           std::ostream& err) {
  if (!run) {
    err << "activedoor sim: " << run.message() << "\n";
    return 2;
  }
  for (const std::string& note : run->trace.notes) out << "note: " << note << "\n";
  out << sim::FormatContacts(run->trace) << sim::FormatResults(run->results)
      << (run->passed() ? "PASS" : "FAIL") << ": " << run->scenario_name << ", " << run->simulated_s
      << " s simulated in " << run->wall_s << " s ("
      << (run->wall_s > 0 ? run->simulated_s / run->wall_s : 0.0)
      << "x real time)\nreport: " << run_dir << "/summary.md\n";
  return run->passed() ? 0 : 1;
}

int Hil(const LockstepRunOptions& lockstep, const HilArgs& hil,
        const runtime::ComponentRegistry& registry, std::ostream& out, std::ostream& err) {
  if (!lockstep.parameters.empty() || lockstep.deployment != kSimLockstepDeployment) {
    err << "activedoor sim: --set, --ground-truth-obstacles and --deployment are for lock-step "
           "runs; --hil uses "
           "deployment/door_*_ecu.yaml\n";
    return 2;
  }
  HilRunOptions options;
  options.realtime = hil.realtime;
  options.scenario = lockstep.scenario;
  options.run_dir = lockstep.run_dir;
  options.interface = hil.interface;
  if (!hil.ecus.empty()) options.ecu_deployments = hil.ecus;
  if (!hil.world.empty()) options.world_deployment = hil.world;
  if (hil.domain) {
    options.domain = *hil.domain;
  } else if (const char* env = std::getenv("ACTIVEDOOR_DOMAIN")) {
    options.domain = std::atoi(env);
  }
  out << "activedoor sim: " << options.scenario
      << (options.realtime ? " in real time" : " on the world's simulated clock") << ", "
      << "DDS domain " << options.domain << ", " << options.ecu_deployments.size()
      << " door ECU process(es)\n"
      << std::flush;
  return Report(RunScenarioHil(options, registry), options.run_dir, out, err);
}

}  // namespace

int SimCommand(const std::vector<std::string>& argv, const runtime::ComponentRegistry& registry,
               std::ostream& out, std::ostream& err) {
  bool quiet = false;
  HilArgs hil;
  std::optional<LockstepRunOptions> options = Parse(argv, quiet, hil, err);
  if (!options) return 2;
  if (options->run_dir.empty()) options->run_dir = DefaultRunDir(options->scenario);
  if (hil.realtime && !hil.enabled) {
    err << "activedoor sim: --realtime is for --hil runs (lock-step runs on its own clock)\n";
    return 2;
  }
  if (hil.enabled) return Hil(*options, hil, registry, out, err);
  out << "activedoor sim: " << options->scenario << " in lock-step\n";
  if (!quiet) {
    options->progress = [&out](const sim::TraceSample& s) {
      out << "  t " << std::fixed << std::setprecision(1) << s.t << " s  angle "
          << std::setprecision(3) << s.angle << " rad  speed " << s.velocity << " rad/s  mode "
          << sim::ModeName(s.mode) << "\n"
          << std::defaultfloat << std::flush;
    };
  }
  return Report(RunScenarioLockstep(*options, registry), options->run_dir, out, err);
}

}  // namespace activedoor::tools
