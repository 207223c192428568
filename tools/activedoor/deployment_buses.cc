#include "deployment_buses.h"

#include <set>
#include <string>

namespace activedoor::tools {

DeploymentBuses::DeploymentBuses(const Deployment& d) {
  constexpr std::string_view kPrefix = "inproc:";
  std::set<std::string> names;
  for (const ComponentConfig& c : d.components) {
    auto it = c.parameters.find("can_interface");
    if (it != c.parameters.end() && it->second.starts_with(kPrefix)) {
      names.insert(it->second.substr(kPrefix.size()));
    }
  }
  for (const std::string& name : names) {
    // A bus someone registered already (a lock-step run, a test) is theirs to keep.
    if (hal::InProcessBuses::Find(name) != nullptr) continue;
    buses_.push_back(std::make_unique<can::InProcessBus>());
    registrations_.push_back(std::make_unique<hal::ScopedInProcessBus>(name, *buses_.back()));
  }
}

}  // namespace activedoor::tools
