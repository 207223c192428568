// `topic pub`: writes samples built from the command line, typed from the IDL.
#include <algorithm>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <limits>
#include <memory>
#include <ostream>
#include <set>
#include <thread>

#include "activedoor/msg/field_text.h"
#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "topic_discovery.h"
#include "topic_fields.h"
#include "topic_subcommands.h"

namespace activedoor::tools {
namespace dds = eprosima::fastdds::dds;
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kOwner = "activedoor topic pub";

eprosima::fastrtps::Duration_t ToDuration(runtime::Duration d) {
  using Limits = std::numeric_limits<std::int32_t>;
  const auto ns = d.count();
  if (ns <= 0 || ns / 1'000'000'000 >= Limits::max()) return eprosima::fastrtps::c_TimeInfinite;
  return {static_cast<std::int32_t>(ns / 1'000'000'000),
          static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

// The smallest finite duration of `all` (0: none is finite).
runtime::Duration SmallestFinite(const std::vector<runtime::Duration>& all) {
  runtime::Duration smallest{0};
  for (runtime::Duration d : all) {
    if (d.count() > 0 && (smallest.count() == 0 || d < smallest)) smallest = d;
  }
  return smallest;
}

// A writer every discovered reader accepts: reliable and transient-local offer at least what
// any reader requests, the deadline and the liveliness lease are the shortest any reader
// requests, the liveliness kind the highest. A sample written is a liveliness assertion.
dds::DataWriterQos WriterQosFor(const std::vector<DiscoveredEndpoint>& readers,
                                dds::DataWriterQos qos) {
  std::vector<runtime::Duration> deadlines, leases;
  int liveliness_kind = 0;
  for (const DiscoveredEndpoint& r : readers) {
    deadlines.push_back(r.qos.deadline);
    leases.push_back(r.qos.liveliness_lease);
    liveliness_kind = std::max(liveliness_kind, r.liveliness_kind);
  }
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  // Readers acknowledge on a heartbeat; the default period (3 s) would hold up the exit.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50'000'000);
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.deadline().period = ToDuration(SmallestFinite(deadlines));
  const runtime::Duration lease = SmallestFinite(leases);
  qos.liveliness().kind = static_cast<dds::LivelinessQosPolicyKind>(liveliness_kind);
  qos.liveliness().lease_duration = ToDuration(lease);
  qos.liveliness().announcement_period = ToDuration(lease / 3);
  qos.data_sharing().off();
  const std::string user = runtime::EncodeEndpointUserData({kOwner, 1});
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(user.begin(), user.end()));
  return qos;
}

// Every partition a reader of the topic reads in, so the writer reaches them all ("" for
// the default partition); empty if all read in the default partition.
std::vector<std::string> ReaderPartitions(const std::vector<DiscoveredEndpoint>& readers) {
  std::set<std::string> all;
  for (const DiscoveredEndpoint& r : readers) {
    if (r.partitions.empty()) all.insert("");
    all.insert(r.partitions.begin(), r.partitions.end());
  }
  if (all == std::set<std::string>{""}) all.clear();
  return {all.begin(), all.end()};
}

// The topic type named `name`: its DDS name or the part after the last "::".
const runtime::TopicType* FindTypeByName(const std::string& name) {
  for (const runtime::TopicType* type : runtime::AllTopicTypes()) {
    const std::string_view full = type->name;
    const std::size_t colon = full.rfind("::");
    if (full == name || (colon != std::string_view::npos && full.substr(colon + 2) == name)) {
      return type;
    }
  }
  return nullptr;
}

std::string TypeNames() {
  std::string names;
  for (const runtime::TopicType* type : runtime::AllTopicTypes()) {
    const std::string_view full = type->name;
    names += (names.empty() ? "" : ", ") + std::string(full.substr(full.rfind("::") + 2));
  }
  return names;
}

// An owned sample of a type-erased topic type.
class OwnedSample {
 public:
  explicit OwnedSample(const runtime::TopicType& type) : type_(type), data_(type.create()) {}
  ~OwnedSample() { type_.destroy(data_); }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  void* get() const { return data_; }

 private:
  const runtime::TopicType& type_;
  void* data_;
};

// The publisher, its writer and the topic, deleted in reverse order.
struct Publication {
  DiscoveryWatcher& watcher;
  dds::Topic* topic = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::DataWriter* writer = nullptr;

  explicit Publication(DiscoveryWatcher& w) : watcher(w) {}
  ~Publication() {
    if (writer != nullptr) publisher->delete_datawriter(writer);
    if (publisher != nullptr) watcher.participant()->delete_publisher(publisher);
    if (topic != nullptr) watcher.participant()->delete_topic(topic);
  }
  Publication(const Publication&) = delete;
  Publication& operator=(const Publication&) = delete;

  int Matched() const {
    dds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    return status.current_count;
  }
};

}  // namespace

int TopicPub(const TopicArgs& args, std::ostream& out, std::ostream& err) {
  const auto fail = [&](int code, const std::string& why) {
    err << "activedoor topic pub: " << why << "\n";
    return code;
  };
  const runtime::TopicType* type = nullptr;
  if (!args.type.empty()) {
    type = FindTypeByName(args.type);
    if (type == nullptr) {
      return fail(2, "--type '" + args.type +
                         "' is not a topic type of this build (one of: " + TypeNames() + ")");
    }
  }
  std::unique_ptr<OwnedSample> sample;
  std::set<std::string> given;  // the fields set from the command line
  auto build = [&](const runtime::TopicType& t) {
    sample = std::make_unique<OwnedSample>(t);
    return ApplyFields(t, sample->get(), args.fields, &given);
  };
  // With the type known, bad fields are reported before any waiting.
  if (type != nullptr) {
    if (auto s = build(*type); !s) return fail(2, s.message());
  }

  auto watcher = DiscoveryWatcher::Create(args.domain);
  if (!watcher) return fail(1, watcher.message());
  // Every reader of the topic should be known before the first sample goes out. With the type
  // given, the topic may be new: then discovery only has to settle.
  bool found = false;
  if (type == nullptr) {
    found = (*watcher)->WatchTopic(args.topic, args.wait).found;
  } else {
    DiscoverySettling rules;
    rules.maximum = std::max(args.wait, rules.minimum + rules.quiet);
    (*watcher)->WaitForSettled(rules, std::chrono::steady_clock::now());
    found = (*watcher)->WaitFor(args.topic, /*writer=*/false, std::chrono::milliseconds(0));
  }
  std::vector<DiscoveredEndpoint> readers;
  std::string discovered_type;
  for (DiscoveredEndpoint& e : (*watcher)->Endpoints()) {
    if (e.topic != args.topic) continue;
    if (discovered_type.empty() || e.is_writer) discovered_type = e.type_name;
    if (!e.is_writer) readers.push_back(std::move(e));
  }
  if (!found && type == nullptr) {
    return fail(1, "topic '" + args.topic + "': not found on domain " +
                       std::to_string(args.domain) + " (waited " +
                       std::to_string(args.wait.count()) +
                       " ms); give --type to publish on a topic nobody uses yet");
  }
  if (type == nullptr) {
    type = runtime::FindTopicType(discovered_type);
    if (type == nullptr) {
      return fail(1, "topic '" + args.topic + "' has type '" + discovered_type +
                         "', which is not in this build's IDL type registry");
    }
    if (auto s = build(*type); !s) return fail(2, s.message());
  } else if (found && discovered_type != type->name) {
    return fail(1, "topic '" + args.topic + "' has type '" + discovered_type + "', not '" +
                       std::string(type->name) + "'");
  }

  Publication pub(**watcher);
  auto topic = (*watcher)->CreateTopic(args.topic, std::string(type->name));
  if (!topic) return fail(1, topic.message());
  pub.topic = *topic;
  dds::DomainParticipant* participant = (*watcher)->participant();
  dds::PublisherQos publisher_qos = participant->get_default_publisher_qos();
  for (const std::string& name : ReaderPartitions(readers)) {
    publisher_qos.partition().push_back(name.c_str());
  }
  pub.publisher = participant->create_publisher(publisher_qos);
  if (pub.publisher == nullptr) return fail(1, "cannot create a publisher");
  pub.writer = pub.publisher->create_datawriter(
      pub.topic, WriterQosFor(readers, pub.publisher->get_default_datawriter_qos()));
  if (pub.writer == nullptr) return fail(1, "topic '" + args.topic + "': cannot create a writer");

  // Every reader discovered so far should match before the first sample goes out; a volatile
  // one would miss it otherwise.
  const auto match_until = Clock::now() + args.wait;
  while (pub.Matched() < static_cast<int>(readers.size()) && Clock::now() < match_until &&
         !topic_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  const long count = args.count > 0 ? args.count : (args.rate > 0 ? 0 : 1);
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / (args.rate > 0 ? args.rate : 1.0)));
  const runtime::SteadyClock stamps;  // the components' clock, so stamps compare with theirs
  auto next = Clock::now();
  long published = 0;
  int matched = 0;  // the most readers matched while writing (a reader may leave early)
  while ((count == 0 || published < count) && !topic_interrupted) {
    if (published > 0) {
      next += period;
      std::this_thread::sleep_until(next);
      if (topic_interrupted) break;
    }
    const long n = published + 1;
    if (!given.contains("header.stamp_ns")) {
      msg::SetField(type->name, sample->get(), "header.stamp_ns",
                    std::to_string(stamps.Now().count()));
    }
    if (!given.contains("header.sequence_number")) {
      msg::SetField(type->name, sample->get(), "header.sequence_number", std::to_string(n));
    }
    if (published == 0) {
      type->print(out, sample->get(), 0);
      out << "---\n" << std::flush;
    }
    if (!pub.writer->write(sample->get())) {
      return fail(1, "topic '" + args.topic + "': write failed");
    }
    ++published;
    matched = std::max(matched, pub.Matched());
  }
  // Reliable: the samples reach every matched reader before the writer goes away.
  pub.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  out << "published " << published << (published == 1 ? " sample" : " samples") << " on '"
      << args.topic << "' to " << matched << (matched == 1 ? " reader" : " readers") << "\n";
  if (matched == 0) err << "activedoor topic pub: no reader matched; nobody received it\n";
  return 0;
}

}  // namespace activedoor::tools
