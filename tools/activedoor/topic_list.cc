// `topic list`: every topic discovered on the domain, once discovery has settled.
#include <cstdio>
#include <map>
#include <ostream>

#include "topic_discovery.h"
#include "topic_subcommands.h"

namespace activedoor::tools {

int TopicList(const TopicArgs& args, std::ostream& out, std::ostream& err) {
  auto watcher = DiscoveryWatcher::Create(args.domain);
  if (!watcher) {
    err << "activedoor topic list: " << watcher.message() << "\n";
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  DiscoverySettling rules;
  rules.maximum = args.wait;
  const auto state = (*watcher)->WaitForSettled(rules, start);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  struct Row {
    std::string type;
    int writers = 0, readers = 0;
  };
  std::map<std::string, Row> rows;  // sorted by topic name
  for (const DiscoveredEndpoint& e : (*watcher)->Endpoints()) {
    Row& row = rows[e.topic];
    if (row.type.empty() || e.is_writer) row.type = e.type_name;
    ++(e.is_writer ? row.writers : row.readers);
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", waited_s);
  if (state == DiscoverySettling::State::kTimedOut) {
    err << "activedoor topic list: discovery had not settled after " << seconds
        << "; the list may be partial (a longer --wait may show more)\n";
  }
  if (!(*watcher)->AnyParticipant()) {
    err << "activedoor topic list: no participant discovered on domain " << args.domain
        << " within " << seconds << " (discovery: " << (*watcher)->DiscoveryProtocol() << ")\n";
    return 0;
  }
  if (rows.empty()) {
    err << "activedoor topic list: no topics discovered on domain " << args.domain
        << " (only participants without endpoints)\n";
    return 0;
  }
  std::size_t topic_width = 0, type_width = 0;
  for (const auto& [topic, row] : rows) {
    topic_width = std::max(topic_width, topic.size());
    type_width = std::max(type_width, row.type.size());
  }
  for (const auto& [topic, row] : rows) {
    out << topic << std::string(topic_width - topic.size() + 2, ' ') << row.type
        << std::string(type_width - row.type.size() + 2, ' ') << row.writers
        << (row.writers == 1 ? " writer, " : " writers, ") << row.readers
        << (row.readers == 1 ? " reader" : " readers") << "\n";
  }
  return 0;
}

}  // namespace activedoor::tools
