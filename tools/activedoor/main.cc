// The `activedoor` command line.
#include <iostream>
#include <string>
#include <vector>

#include "all_components.h"
#include "can_command.h"
#include "component_command.h"
#include "launch.h"
#include "sim_command.h"
#include "topic_command.h"

namespace {

constexpr const char* kUsage = R"(usage: activedoor <command> [args]

commands:
  sim <scenario.yaml> [--out DIR] [--deployment F] [--quiet]
                        run the door stack against a scenario in lock-step; writes a run
                        folder (summary, trace, plots, topic recording)
  launch <deployment.yaml> [--domain N] [--duration S]
                        start the components of one ECU configuration in this process
  topic list | echo <topic> | hz <topic> | info <topic> | pub <topic> <fields>  [--domain N]
                        inspect a running system over DDS, or write to it
  can dump [--count N] [--timeout S] | send <Message.Signal=value ...> [--counter N]
                        read and write the door bus by name (DBC, E2E)  [--interface I] [--dbc F]
  can check <FILE.dbc> [--strict]
                        load any vehicle's DBC: its warnings (file:line) and counts
  component list | describe <type>
                        the component types of this build, their ports and parameters

The DDS domain is the deployment's (default 42); --domain or ACTIVEDOOR_DOMAIN override it.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  activedoor::runtime::ComponentRegistry registry;
  activedoor::tools::RegisterAllComponents(registry);

  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "launch")
    return activedoor::tools::LaunchCommand(rest, registry, std::cout, std::cerr);
  if (command == "sim") return activedoor::tools::SimCommand(rest, registry, std::cout, std::cerr);
  if (command == "topic") return activedoor::tools::TopicCommand(rest, std::cout, std::cerr);
  if (command == "can") return activedoor::tools::CanCommand(rest, std::cout, std::cerr);
  if (command == "component") {
    return activedoor::tools::ComponentCommand(rest, registry, std::cout, std::cerr);
  }
  std::cerr << "activedoor: unknown command '" << command << "'\n" << kUsage;
  return 2;
}
