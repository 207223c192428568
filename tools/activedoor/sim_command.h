#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "activedoor/runtime/registry.h"

namespace activedoor::tools {

// `activedoor sim <scenario.yaml> [--out DIR] [--deployment F] [--quiet]`: runs the 1-DOF
// door stack against the scenario in lock-step and writes the run folder. Exit status 0 when
// every expectation holds, 1 when one fails, 2 on bad arguments or configuration.
int SimCommand(const std::vector<std::string>& args, const runtime::ComponentRegistry& registry,
               std::ostream& out, std::ostream& err);

}  // namespace activedoor::tools
