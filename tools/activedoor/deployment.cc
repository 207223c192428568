#include "deployment.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <set>

#include "activedoor/config/document.h"

namespace activedoor::tools {
namespace {

using runtime::Error;

// A run of more than a day is a typo; a deployment without duration_s runs until stopped.
constexpr config::Quantity kDuration = config::Quantity::Positive("s", 86400.0);
// DDS domain ids map onto UDP ports; 0..232 is the range valid for the default port mapping.
constexpr std::int64_t kMaxDomain = 232;

// Names become topic owners and DDS participant names: keep them plain.
std::optional<std::string> Name(const config::Node& node) {
  const std::optional<std::string> text = node.Text();
  if (!text) return std::nullopt;
  if (text->empty() || !std::all_of(text->begin(), text->end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
      })) {
    node.Fail("expected a name of letters, digits, '_' and '.'");
    return std::nullopt;
  }
  return text;
}

// A map of single values (parameters, remaps, topic overrides).
std::map<std::string, std::string> StringMap(const config::Node& node) {
  std::map<std::string, std::string> out;
  if (!node.present() || !node.ExpectMap()) return out;
  for (const config::Node& entry : node.Children()) {
    if (!entry.IsScalar()) {
      entry.Fail("expected a single value");
      continue;
    }
    out[entry.key()] = entry.text();
  }
  return out;
}

std::string Known(const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  return known;
}

std::optional<ComponentConfig> ParseComponent(const config::Node& node,
                                              const runtime::ComponentRegistry& registry) {
  if (!node.ExpectMap({"name", "type", "door", "parameters", "remap"})) return std::nullopt;
  ComponentConfig c;
  c.where = node.problems().file() + ":" + std::to_string(node.line());
  const std::optional<std::string> name = Name(node["name"]);
  node["name"].Require();
  const config::Node type = node["type"];
  if (type.Require()) {
    c.type = type.text();
    if (!type.IsScalar()) {
      type.Fail("expected text");
    } else if (registry.Find(c.type) == nullptr) {
      type.Fail("unknown component type (known: " + Known(registry.names()) + ")");
    }
  }
  if (node["door"].present()) c.door = Name(node["door"]).value_or("");
  const config::Node parameters = node["parameters"];
  c.parameters = StringMap(parameters);
  for (const config::Node& p : parameters.Children()) {
    c.parameter_where[p.key()] = node.problems().file() + ":" + std::to_string(p.line());
  }
  c.remap = StringMap(node["remap"]);
  if (!name) return std::nullopt;
  c.name = *name;
  return c;
}

}  // namespace

runtime::Expected<Deployment> LoadDeployment(const std::string& path,
                                             const runtime::ComponentRegistry& registry) {
  auto doc = config::Document::Load(path, "deployment file");
  if (!doc) return Error{doc.message()};
  const config::Node& root = doc->root();
  root.ExpectMap({"ecu", "door", "binding", "clock", "domain", "duration_s", "seed", "qos_profiles",
                  "same_host_transport", "topics", "components"});
  Deployment d;
  d.path = path;
  if (root["ecu"].Require()) d.ecu = Name(root["ecu"]).value_or("");
  d.door = Name(root["door"]).value_or("front_left");
  if (auto b = root["binding"].OneOf({"fastdds", "lockstep"})) {
    d.binding = *b == 0 ? Binding::kFastDds : Binding::kLockstep;
  }
  if (auto c = root["clock"].OneOf({"realtime", "simulated"})) {
    d.clock = *c == 0 ? ClockMode::kRealtime : ClockMode::kSimulated;
  }
  if (auto domain = root["domain"].Integer(0, kMaxDomain)) d.domain = static_cast<int>(*domain);
  if (auto t = root["same_host_transport"].OneOf({"shared_memory", "udp"})) {
    d.shared_memory = *t == 0;
  }
  if (auto s = root["duration_s"].Number(kDuration)) d.duration_s = *s;
  if (auto seed = root["seed"].Integer(0, std::numeric_limits<std::int64_t>::max())) {
    d.seed = static_cast<std::uint64_t>(*seed);
  }
  if (const config::Node n = root["qos_profiles"]; n.present()) {
    if (auto name = n.Text()) {
      const auto file = std::filesystem::path(path).parent_path() / *name;
      auto table = runtime::QosTable::Load(file.string());
      if (table) {
        d.qos = std::move(*table);
      } else {
        n.Fail("does not load:\n" + table.message());
      }
    }
  }
  for (const config::Node& topic : root["topics"].Children()) {
    if (topic.IsScalar() && d.qos.Find(topic.text()) == nullptr) {
      topic.Fail("unknown QoS profile");
    }
  }
  for (const auto& [topic, profile] : StringMap(root["topics"]))
    d.qos.OverrideTopic(topic, profile);
  const config::Node components = root["components"];
  if (!components.IsList() || components.size() == 0) {
    components.Fail("expected a non-empty list of components");
  }
  std::set<std::string> names;
  for (const config::Node& entry : components.Children()) {
    std::optional<ComponentConfig> c = ParseComponent(entry, registry);
    if (!c) continue;
    if (!names.insert(c->name).second) {
      entry["name"].Fail("name used twice in this deployment");
    }
    if (c->door.empty()) c->door = d.door;
    d.components.push_back(std::move(*c));
  }
  if (runtime::Status s = doc->Finish(); !s) return Error{s.message()};
  return d;
}

runtime::Status CheckParameters(const ComponentConfig& config,
                                const runtime::Component& component) {
  const auto& specs = component.parameter_specs();
  std::string problems;
  for (const auto& [key, text] : config.parameters) {
    const std::string where = config.parameter_where.at(key) + ": components." + config.name +
                              ".parameters." + key + ": " + config::Shorten(text) + ": ";
    auto spec = std::find_if(specs.begin(), specs.end(),
                             [&](const runtime::ParameterSpec& s) { return s.name == key; });
    std::string why;
    if (spec == specs.end()) {
      std::vector<std::string> known;
      for (const auto& s : specs) known.push_back(s.name);
      why = "unknown parameter of " + config.type + " (known: " + Known(known) + ")";
    } else if (auto value = runtime::ParseParameterValue(*spec, text); !value) {
      why = value.message();
    }
    if (!why.empty()) problems += (problems.empty() ? "" : "\n") + where + why;
  }
  if (!problems.empty()) return Error{problems};
  return {};
}

runtime::Status AddComponents(const Deployment& d, const runtime::ComponentRegistry& registry,
                              runtime::Executor& executor) {
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    const ComponentConfig& c = d.components[i];
    auto component =
        registry.Find(c.type)->create(executor.MakeContext(c.name, c.door, c.remap, d.seed + i));
    if (runtime::Status s = CheckParameters(c, *component); !s) return s;
    if (runtime::Status s = executor.Add(std::move(component), c.parameters); !s) {
      return runtime::Error{c.where + ": " + s.message()};
    }
  }
  return {};
}

}  // namespace activedoor::tools
