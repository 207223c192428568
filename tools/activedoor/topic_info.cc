// `topic info`: every endpoint of a topic with owner and QoS, and every writer x reader pair
// checked with the runtime's request-versus-offered rules.
#include <cstdio>
#include <ostream>

#include "topic_discovery.h"
#include "topic_subcommands.h"

namespace activedoor::tools {
namespace {

std::string Millis(runtime::Duration d) {
  if (d.count() == 0) return "infinite";
  const double ms = std::chrono::duration<double, std::milli>(d).count();
  char text[32];
  std::snprintf(text, sizeof text, "%g ms", ms);
  return text;
}

const char* LivelinessKind(int kind) {
  switch (kind) {
    case 0:
      return "automatic";
    case 1:
      return "manual_by_participant";
    default:
      return "manual_by_topic";
  }
}

std::string Label(const DiscoveredEndpoint& e, int index) {
  return std::string(e.is_writer ? "writer " : "reader ") + std::to_string(index) + " (" +
         (e.user_data.owner.empty() ? e.participant : e.user_data.owner) + ")";
}

void PrintEndpoint(std::ostream& out, const DiscoveredEndpoint& e, int index) {
  out << "  " << Label(e, index) << "\n"
      << "    guid:        " << e.guid << "\n"
      << "    participant: " << e.participant << "\n"
      << "    owner:       " << (e.user_data.owner.empty() ? "-" : e.user_data.owner) << "\n"
      << "    qos:         " << runtime::ToString(e.qos.reliability) << ", " << e.durability_name
      << ", keep_last " << (e.qos.depth > 0 ? std::to_string(e.qos.depth) : "?") << ", deadline "
      << Millis(e.qos.deadline) << ", liveliness " << LivelinessKind(e.liveliness_kind) << " lease "
      << Millis(e.qos.liveliness_lease) << "\n"
      << "    partition:   " << PartitionsText(e.partitions) << "\n";
}

// Why a pair does not match. IncompatiblePolicies covers what a QosProfile can express;
// foreign endpoints may also use manual liveliness, which ranks above automatic, and
// partitions (DDS does not count a partition mismatch as incompatible QoS, but the pair does
// not match all the same).
std::vector<std::string> Incompatibilities(const DiscoveredEndpoint& w,
                                           const DiscoveredEndpoint& r) {
  std::vector<std::string> why = runtime::IncompatiblePolicies(w.qos, r.qos);
  if (w.liveliness_kind < r.liveliness_kind) {
    why.push_back(std::string("liveliness kind: reader requests ") +
                  LivelinessKind(r.liveliness_kind) + ", writer offers " +
                  LivelinessKind(w.liveliness_kind));
  }
  if (!PartitionsMatch(w.partitions, r.partitions)) {
    why.push_back("partition: writer in " + PartitionsText(w.partitions) + ", reader in " +
                  PartitionsText(r.partitions) + ", none in common");
  }
  return why;
}

}  // namespace

int TopicInfo(const TopicArgs& args, std::ostream& out, std::ostream& err) {
  auto watcher = DiscoveryWatcher::Create(args.domain);
  if (!watcher) {
    err << "activedoor topic info: " << watcher.message() << "\n";
    return 1;
  }
  const DiscoveryWatcher::TopicWatch watch = (*watcher)->WatchTopic(args.topic, args.wait);
  if (!watch.found) {
    err << "activedoor topic info: topic '" << args.topic << "': not found on domain "
        << args.domain << " (waited " << args.wait.count()
        << " ms, discovery: " << (*watcher)->DiscoveryProtocol() << ")\n";
    return 1;
  }
  if (!watch.settled) {
    err << "activedoor topic info: discovery had not settled; endpoints may be missing\n";
  }

  std::vector<DiscoveredEndpoint> writers, readers;
  for (DiscoveredEndpoint& e : (*watcher)->Endpoints()) {
    if (e.topic == args.topic) (e.is_writer ? writers : readers).push_back(std::move(e));
  }
  const std::string& type = writers.empty() ? readers.front().type_name : writers.front().type_name;
  out << "topic: " << args.topic << "\ntype:  " << type << "\n";
  out << "writers: " << writers.size() << "\n";
  for (std::size_t i = 0; i < writers.size(); ++i) PrintEndpoint(out, writers[i], int(i) + 1);
  out << "readers: " << readers.size() << "\n";
  for (std::size_t i = 0; i < readers.size(); ++i) PrintEndpoint(out, readers[i], int(i) + 1);

  out << "matching:\n";
  if (writers.empty() || readers.empty()) out << "  (no writer x reader pair)\n";
  for (std::size_t w = 0; w < writers.size(); ++w) {
    for (std::size_t r = 0; r < readers.size(); ++r) {
      const auto why = Incompatibilities(writers[w], readers[r]);
      const bool type_ok = writers[w].type_name == readers[r].type_name;
      out << "  " << Label(writers[w], int(w) + 1) << " -> " << Label(readers[r], int(r) + 1)
          << ": " << (why.empty() && type_ok ? "match" : "INCOMPATIBLE") << "\n";
      if (!type_ok) {
        out << "    type: writer has '" << writers[w].type_name << "', reader '"
            << readers[r].type_name << "'\n";
      }
      for (const std::string& line : why) out << "    " << line << "\n";
    }
  }
  return 0;
}

}  // namespace activedoor::tools
