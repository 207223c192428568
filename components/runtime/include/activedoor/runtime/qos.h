// Quality of service, vendor-neutral. A profile per class of topic (control-loop data,
// commands/events, the latest state, diagnostics) is chosen by deployment data
// (deployment/qos_profiles.yaml); bindings map a profile onto their own QoS policies.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/result.h"

namespace activedoor::runtime {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };

struct QosProfile {
  std::string name;
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int depth = 1;                 // keep-last history depth
  Duration deadline{0};          // 0: no deadline; writers promise, readers request
  Duration liveliness_lease{0};  // 0: infinite; automatic liveliness otherwise
};

std::string ToString(Reliability r);
std::string ToString(Durability d);

// Why a writer and a reader with these profiles would not match under the DDS
// request-versus-offered rules: one line per incompatible policy, empty when they match.
std::vector<std::string> IncompatiblePolicies(const QosProfile& writer, const QosProfile& reader);

// Named profiles plus per-topic overrides, as a deployment gives them.
class QosTable {
 public:
  // The built-in profiles: control, command, state, diagnostics.
  static QosTable Defaults();
  // Reads profiles from a YAML file ("profiles: {name: {reliability, durability, depth,
  // deadline_ms, liveliness_lease_ms}}"); unknown and duplicate keys and values out of range
  // are errors, one a line, as "file:line: key: value: why".
  static Expected<QosTable> Load(const std::string& path);

  const QosProfile* Find(const std::string& profile) const;
  void Set(QosProfile profile) { profiles_[profile.name] = std::move(profile); }
  // Topic `topic` uses `profile` instead of the class its port declares.
  void OverrideTopic(const std::string& topic, std::string profile) {
    topic_profiles_[topic] = std::move(profile);
  }
  // The profile for a port of `topic` declared with `profile_class`.
  Expected<QosProfile> Resolve(const std::string& topic, const std::string& profile_class) const;

 private:
  std::map<std::string, QosProfile> profiles_;
  std::map<std::string, std::string> topic_profiles_;
};

}  // namespace activedoor::runtime
