#include "deployment.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

namespace activedoor::tools {
namespace {

using runtime::Error;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  std::string Where(const YAML::Node& node) const {
    return path_ + ":" + std::to_string(node.Mark().line + 1);
  }
  Error Bad(const YAML::Node& node, const std::string& key, const std::string& why) const {
    const std::string value = node.IsScalar() ? " '" + node.Scalar() + "'" : "";
    return Error{Where(node) + ": " + key + value + ": " + why};
  }
  runtime::Expected<std::string> Name(const YAML::Node& node, const std::string& key) const {
    // Names become topic owners and DDS participant names: keep them plain.
    if (!node.IsScalar() || node.Scalar().empty() ||
        !std::all_of(node.Scalar().begin(), node.Scalar().end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
        })) {
      return Bad(node, key, "expected a name of letters, digits, '_' and '.'");
    }
    return node.Scalar();
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

runtime::Status CheckKeys(const Reader& r, const YAML::Node& map, const std::string& prefix,
                          const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      return Error{r.Where(kv.first) + ": " + prefix + key + ": unknown key (expected one of " +
                   list + ")"};
    }
  }
  return {};
}

runtime::Expected<std::map<std::string, std::string>> StringMap(const Reader& r,
                                                                const YAML::Node& node,
                                                                const std::string& key) {
  std::map<std::string, std::string> out;
  if (!node) return out;
  if (!node.IsMap()) return r.Bad(node, key, "expected a map");
  for (const auto& kv : node) {
    if (!kv.second.IsScalar()) {
      return r.Bad(kv.second, key + "." + kv.first.Scalar(), "expected a single value");
    }
    out[kv.first.Scalar()] = kv.second.Scalar();
  }
  return out;
}

runtime::Expected<ComponentConfig> ParseComponent(const Reader& r, const YAML::Node& node,
                                                  const std::string& key,
                                                  const runtime::ComponentRegistry& registry) {
  if (!node.IsMap()) return r.Bad(node, key, "expected a map with name, type, parameters");
  if (auto s = CheckKeys(r, node, key + ".", {"name", "type", "door", "parameters", "remap"}); !s) {
    return Error{s.message()};
  }
  ComponentConfig c;
  c.where = r.Where(node);
  if (!node["name"]) return Error{c.where + ": " + key + ": missing key 'name'"};
  if (!node["type"]) return Error{c.where + ": " + key + ": missing key 'type'"};
  auto name = r.Name(node["name"], key + ".name");
  if (!name) return Error{name.message()};
  c.name = *name;
  c.type = node["type"].Scalar();
  if (registry.Find(c.type) == nullptr) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    return r.Bad(node["type"], key + ".type", "unknown component type (known: " + known + ")");
  }
  if (node["door"]) {
    auto door = r.Name(node["door"], key + ".door");
    if (!door) return Error{door.message()};
    c.door = *door;
  }
  auto parameters = StringMap(r, node["parameters"], key + ".parameters");
  if (!parameters) return Error{parameters.message()};
  c.parameters = *parameters;
  for (const auto& kv : node["parameters"]) {
    c.parameter_where[kv.first.Scalar()] = r.Where(kv.second);
  }
  auto remap = StringMap(r, node["remap"], key + ".remap");
  if (!remap) return Error{remap.message()};
  c.remap = *remap;
  return c;
}

}  // namespace

runtime::Expected<Deployment> LoadDeployment(const std::string& path,
                                             const runtime::ComponentRegistry& registry) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Error{path + ": cannot open deployment file"};
  } catch (const YAML::Exception& e) {
    return Error{path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg};
  }
  const Reader r(path);
  if (!root.IsMap()) return Error{path + ": expected a map at the top level"};
  if (auto s = CheckKeys(r, root, "",
                         {"ecu", "door", "binding", "clock", "domain", "duration_s", "seed", "qos_profiles",
                          "topics", "components"});
      !s) {
    return Error{s.message()};
  }
  Deployment d;
  d.path = path;
  if (!root["ecu"]) return Error{path + ": missing key 'ecu'"};
  auto ecu = r.Name(root["ecu"], "ecu");
  if (!ecu) return Error{ecu.message()};
  d.ecu = *ecu;
  d.door = "front_left";
  if (root["door"]) {
    auto door = r.Name(root["door"], "door");
    if (!door) return Error{door.message()};
    d.door = *door;
  }
  if (const YAML::Node b = root["binding"]) {
    if (b.Scalar() == "fastdds")
      d.binding = Binding::kFastDds;
    else if (b.Scalar() == "lockstep")
      d.binding = Binding::kLockstep;
    else
      return r.Bad(b, "binding", "expected fastdds or lockstep");
  }
  if (const YAML::Node c = root["clock"]) {
    if (c.Scalar() == "realtime")
      d.clock = ClockMode::kRealtime;
    else if (c.Scalar() == "simulated")
      d.clock = ClockMode::kSimulated;
    else
      return r.Bad(c, "clock", "expected realtime or simulated");
    if (d.binding == Binding::kLockstep && d.clock == ClockMode::kRealtime) {
      return r.Bad(c, "clock", "a lockstep binding always runs on its own simulated clock");
    }
  }
  if (const YAML::Node n = root["domain"]) {
    // DDS domain ids map onto UDP ports; 0..232 is the range valid for the default port mapping.
    if (!YAML::convert<int>::decode(n, d.domain) || d.domain < 0 || d.domain > 232) {
      return r.Bad(n, "domain", "expected an integer in [0, 232]");
    }
  }
  if (const YAML::Node n = root["duration_s"]) {
    double s = 0;
    if (!YAML::convert<double>::decode(n, s) || !(s > 0)) {
      return r.Bad(n, "duration_s", "expected a number of seconds > 0");
    }
    d.duration_s = s;
  }
  if (const YAML::Node n = root["seed"]) {
    if (!YAML::convert<std::uint64_t>::decode(n, d.seed)) {
      return r.Bad(n, "seed", "expected a non-negative integer");
    }
  }
  if (const YAML::Node n = root["qos_profiles"]) {
    const auto file = std::filesystem::path(path).parent_path() / n.Scalar();
    auto table = runtime::QosTable::Load(file.string());
    if (!table) return Error{r.Where(n) + ": qos_profiles: " + table.message()};
    d.qos = std::move(*table);
  }
  auto topics = StringMap(r, root["topics"], "topics");
  if (!topics) return Error{topics.message()};
  for (const auto& [topic, profile] : *topics) {
    if (d.qos.Find(profile) == nullptr) {
      return r.Bad(root["topics"][topic], "topics." + topic, "unknown QoS profile");
    }
    d.qos.OverrideTopic(topic, profile);
  }
  const YAML::Node components = root["components"];
  if (!components || !components.IsSequence() || components.size() == 0) {
    return Error{path + ": 'components' must be a non-empty list"};
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < components.size(); ++i) {
    const std::string key = "components[" + std::to_string(i) + "]";
    auto c = ParseComponent(r, components[i], key, registry);
    if (!c) return Error{c.message()};
    if (!names.insert(c->name).second) {
      return r.Bad(components[i]["name"], key + ".name", "name used twice in this deployment");
    }
    if (c->door.empty()) c->door = d.door;
    d.components.push_back(std::move(*c));
  }
  return d;
}

runtime::Status CheckParameters(const ComponentConfig& config,
                                const runtime::Component& component) {
  const auto& specs = component.parameter_specs();
  for (const auto& [key, text] : config.parameters) {
    const std::string where =
        config.parameter_where.at(key) + ": components." + config.name + ".parameters." + key;
    auto spec = std::find_if(specs.begin(), specs.end(),
                             [&](const runtime::ParameterSpec& s) { return s.name == key; });
    if (spec == specs.end()) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      return runtime::Error{where + " '" + text + "': unknown parameter of " + config.type +
                            " (known: " + known + ")"};
    }
    auto value = runtime::ParseParameter(*spec, text);
    if (!value) return runtime::Error{where + ": " + value.message()};
  }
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
