#include "activedoor/runtime/qos.h"

#include <chrono>
#include <cstdint>

#include "activedoor/config/document.h"

namespace activedoor::runtime {
namespace {

// Deadlines and leases in milliseconds, 0 = none. Beyond a minute neither watches anything a
// door does (a door moves for seconds), so such a value is a typo.
constexpr config::Quantity kMilliseconds = config::Quantity::In("ms", 0.0, 60000.0);
// Keep-last history: one sample for control data, a few for events; ten thousand samples of
// one topic would be a memory leak, not a history.
constexpr std::int64_t kMaxDepth = 10000;

Duration Milliseconds(double ms) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::milli>(ms));
}

QosProfile ParseProfile(const config::Node& node) {
  QosProfile p;
  p.name = node.key();
  if (!node.ExpectMap(
          {"reliability", "durability", "depth", "deadline_ms", "liveliness_lease_ms"})) {
    return p;
  }
  if (auto r = node["reliability"].OneOf({"reliable", "best_effort"})) {
    p.reliability = *r == 0 ? Reliability::kReliable : Reliability::kBestEffort;
  }
  if (auto d = node["durability"].OneOf({"volatile", "transient_local"})) {
    p.durability = *d == 0 ? Durability::kVolatile : Durability::kTransientLocal;
  }
  if (auto depth = node["depth"].Integer(1, kMaxDepth)) p.depth = static_cast<int>(*depth);
  if (auto ms = node["deadline_ms"].Number(kMilliseconds)) p.deadline = Milliseconds(*ms);
  if (auto ms = node["liveliness_lease_ms"].Number(kMilliseconds)) {
    p.liveliness_lease = Milliseconds(*ms);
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
  t.Set({"command", Reliability::kReliable, Durability::kVolatile, 16, Duration{0}, Duration{0}});
  // The latest state (door mode): kept for late joiners.
  t.Set(
      {"state", Reliability::kReliable, Durability::kTransientLocal, 1, Duration{0}, Duration{0}});
  // Diagnostics: health and faults, a small history for late tools.
  t.Set({"diagnostics", Reliability::kReliable, Durability::kTransientLocal, 4, Duration{0},
         Duration{0}});
  return t;
}

Expected<QosTable> QosTable::Load(const std::string& path) {
  auto doc = config::Document::Load(path, "QoS profile file");
  if (!doc) return Error{doc.message()};
  const config::Node& root = doc->root();
  QosTable table = Defaults();
  root.ExpectMap({"profiles"});
  const config::Node profiles = root["profiles"];
  if (profiles.Require() && profiles.ExpectMap()) {
    for (const config::Node& profile : profiles.Children()) table.Set(ParseProfile(profile));
  }
  if (Status s = doc->Finish(); !s) return Error{s.message()};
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
