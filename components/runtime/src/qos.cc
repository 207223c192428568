#include "activedoor/runtime/qos.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <set>

namespace activedoor::runtime {
namespace {

std::string Where(const std::string& path, const YAML::Node& node) {
  return path + ":" + std::to_string(node.Mark().line + 1);
}

Expected<Duration> Milliseconds(const std::string& where, const std::string& key,
                                const YAML::Node& value) {
  double ms = 0;
  if (!YAML::convert<double>::decode(value, ms) || ms < 0) {
    return Error{where + ": " + key + ": '" + value.Scalar() +
                 "' is not a duration in milliseconds >= 0"};
  }
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::milli>(ms));
}

Expected<QosProfile> ParseProfile(const std::string& path, const std::string& name,
                                  const YAML::Node& node) {
  QosProfile p;
  p.name = name;
  if (!node.IsMap()) return Error{Where(path, node) + ": profiles." + name + ": expected a map"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string where = Where(path, kv.second);
    const std::string full = "profiles." + name + "." + key;
    const std::string value = kv.second.IsScalar() ? kv.second.Scalar() : "";
    if (key == "reliability") {
      if (value == "reliable") p.reliability = Reliability::kReliable;
      else if (value == "best_effort") p.reliability = Reliability::kBestEffort;
      else return Error{where + ": " + full + ": '" + value + "' is not reliable|best_effort"};
    } else if (key == "durability") {
      if (value == "volatile") p.durability = Durability::kVolatile;
      else if (value == "transient_local") p.durability = Durability::kTransientLocal;
      else return Error{where + ": " + full + ": '" + value + "' is not volatile|transient_local"};
    } else if (key == "depth") {
      int depth = 0;
      if (!YAML::convert<int>::decode(kv.second, depth) || depth < 1 || depth > 10000) {
        return Error{where + ": " + full + ": '" + value + "' is not an integer in [1, 10000]"};
      }
      p.depth = depth;
    } else if (key == "deadline_ms" || key == "liveliness_lease_ms") {
      auto d = Milliseconds(where, full, kv.second);
      if (!d) return Error{d.message()};
      (key == "deadline_ms" ? p.deadline : p.liveliness_lease) = *d;
    } else {
      return Error{where + ": " + full +
                   ": unknown key (expected reliability, durability, depth, deadline_ms, "
                   "liveliness_lease_ms)"};
    }
  }
  return p;
}

// 0 means "infinite" for deadline and lease; map it to a comparable value.
Duration Finite(Duration d) { return d.count() == 0 ? Duration::max() : d; }

}  // namespace

std::string ToString(Reliability r) {
  return r == Reliability::kReliable ? "reliable" : "best_effort";
}
std::string ToString(Durability d) {
  return d == Durability::kTransientLocal ? "transient_local" : "volatile";
}

std::vector<std::string> IncompatiblePolicies(const QosProfile& writer, const QosProfile& reader) {
  std::vector<std::string> why;
  if (writer.reliability == Reliability::kBestEffort &&
      reader.reliability == Reliability::kReliable) {
    why.push_back("reliability: reader requests reliable, writer offers best_effort");
  }
  if (writer.durability == Durability::kVolatile &&
      reader.durability == Durability::kTransientLocal) {
    why.push_back("durability: reader requests transient_local, writer offers volatile");
  }
  if (Finite(writer.deadline) > Finite(reader.deadline)) {
    why.push_back("deadline: writer offers a period longer than the reader requests");
  }
  if (Finite(writer.liveliness_lease) > Finite(reader.liveliness_lease)) {
    why.push_back("liveliness: writer's lease duration is longer than the reader requests");
  }
  return why;
}

QosTable QosTable::Defaults() {
  using std::chrono::milliseconds;
  QosTable t;
  // Control-loop data: only the newest sample matters, a late one is worse than none.
  t.Set({"control", Reliability::kBestEffort, Durability::kVolatile, 1, milliseconds(20),
         milliseconds(500)});
  // Commands and events: every one must arrive, in order.
  t.Set({"command", Reliability::kReliable, Durability::kVolatile, 16, Duration{0},
         Duration{0}});
  // The latest state (door mode): kept for late joiners.
  t.Set({"state", Reliability::kReliable, Durability::kTransientLocal, 1, Duration{0},
         Duration{0}});
  // Diagnostics: health and faults, a small history for late tools.
  t.Set({"diagnostics", Reliability::kReliable, Durability::kTransientLocal, 4, Duration{0},
         Duration{0}});
  return t;
}

Expected<QosTable> QosTable::Load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Error{path + ": cannot open QoS profile file"};
  } catch (const YAML::Exception& e) {
    return Error{path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
  QosTable table = Defaults();
  const YAML::Node profiles = root["profiles"];
  if (!profiles || !profiles.IsMap()) {
    return Error{path + ": expected a top-level map 'profiles'"};
  }
  for (const auto& kv : profiles) {
    auto profile = ParseProfile(path, kv.first.as<std::string>(), kv.second);
    if (!profile) return Error{profile.message()};
    table.Set(std::move(*profile));
  }
  return table;
}

const QosProfile* QosTable::Find(const std::string& profile) const {
  auto it = profiles_.find(profile);
  return it == profiles_.end() ? nullptr : &it->second;
}

Expected<QosProfile> QosTable::Resolve(const std::string& topic,
                                       const std::string& profile_class) const {
  auto over = topic_profiles_.find(topic);
  const std::string& name = over == topic_profiles_.end() ? profile_class : over->second;
  if (const QosProfile* p = Find(name)) return *p;
  return Error{"topic '" + topic + "': unknown QoS profile '" + name + "'"};
}

}  // namespace activedoor::runtime
