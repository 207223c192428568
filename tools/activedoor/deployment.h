// A deployment: the components of one ECU configuration, with binding, domain, QoS and
// parameters, read from deployment/*.yaml. Placement is data; nothing of it is compiled in.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/runtime/component.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/qos.h"
#include "activedoor/runtime/registry.h"
#include "activedoor/runtime/result.h"

namespace activedoor::tools {

struct ComponentConfig {
  std::string name;
  std::string type;
  std::string door;  // defaults to the deployment's door
  runtime::ParameterMap parameters;
  std::map<std::string, std::string> parameter_where;  // parameter -> "file:line"
  std::map<std::string, std::string> remap;
  std::string where;  // "file:line" of the entry
};

enum class Binding { kFastDds, kLockstep };
// The clock a deployment's components read: the steady clock, or a simulated one that the
// world steps.
enum class ClockMode { kRealtime, kSimulated };

struct Deployment {
  std::string path;
  std::string ecu;
  std::string door;
  Binding binding = Binding::kFastDds;
  ClockMode clock = ClockMode::kRealtime;
  int domain = 42;
  // same_host_transport: how this ECU's participant reaches processes of its own host on the
  // wall clock: Fast DDS's shared memory beside UDP (the default), or UDP alone, as ECUs that
  // stand for separate units meet over the network (FastDdsOptions::shared_memory).
  bool shared_memory = true;
  std::optional<double> duration_s;  // lock-step: simulated time to run; real time: wall time
  std::uint64_t seed = 1;
  runtime::QosTable qos = runtime::QosTable::Defaults();
  std::vector<ComponentConfig> components;
};

// Reads and checks a deployment file. Every problem reads "file:line: key: value: why" (one a
// line, all of them at once); a component is addressed by its name,
// components.<name>.parameters.<key>.
runtime::Expected<Deployment> LoadDeployment(const std::string& path,
                                             const runtime::ComponentRegistry& registry);

// Creates every component of `d` and adds it to `executor` (configured, not yet activated);
// a bad parameter or configuration is an error naming the deployment file and line.
runtime::Status AddComponents(const Deployment& d, const runtime::ComponentRegistry& registry,
                              runtime::Executor& executor);

// Checks the configured parameters against the component's declared schema: a bad one reads
// "file:line: components.<name>.parameters.<key>: value: why".
runtime::Status CheckParameters(const ComponentConfig& config, const runtime::Component& component);

}  // namespace activedoor::tools
