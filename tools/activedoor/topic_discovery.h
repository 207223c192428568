// A Fast DDS participant that watches discovery on one domain, for the topic subcommands.
#pragma once

#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/qos.h"
#include "activedoor/runtime/result.h"
#include "topic_discovery_rules.h"

namespace activedoor::tools {

// One writer or reader as discovery announced it.
struct DiscoveredEndpoint {
  bool is_writer = false;
  std::string topic;
  std::string type_name;
  std::string guid;
  std::string participant;              // its participant's name ("?" if not yet known)
  runtime::EndpointUserData user_data;  // owner and depth, if a runtime endpoint
  runtime::QosProfile qos;              // as offered (writer) or requested (reader)
  int liveliness_kind = 0;              // 0 automatic, 1 manual by participant, 2 by topic
  std::string durability_name;          // the announced kind, also TRANSIENT / PERSISTENT
  std::vector<std::string> partitions;  // of its publisher or subscriber; empty: the default
};

// The participant takes the discovery configuration the ECUs take: the XML profiles Fast DDS
// loads (FASTRTPS_DEFAULT_PROFILES_FILE, DEFAULT_FASTRTPS_PROFILES.xml) and ROS_DISCOVERY_SERVER.
// Where discovery goes through a discovery server it joins as a SUPER_CLIENT: a plain client
// learns only of endpoints that match its own, and a tool has to see all of them.
class DiscoveryWatcher final : private eprosima::fastdds::dds::DomainParticipantListener {
 public:
  static runtime::Expected<std::unique_ptr<DiscoveryWatcher>> Create(int domain);
  ~DiscoveryWatcher() override;
  DiscoveryWatcher(const DiscoveryWatcher&) = delete;
  DiscoveryWatcher& operator=(const DiscoveryWatcher&) = delete;

  // Endpoints of other participants, sorted by topic, writers first, then by guid.
  std::vector<DiscoveredEndpoint> Endpoints() const;
  // Waits up to `timeout` for an endpoint (a writer, if `writer`) of `topic`; true when seen.
  bool WaitFor(const std::string& topic, bool writer, std::chrono::milliseconds timeout);
  // Waits until discovery has settled by `rules`, counting from `since`; returns kSettled or
  // kTimedOut (then the endpoints may be partial), kWatching only when interrupted by SIGINT.
  DiscoverySettling::State WaitForSettled(const DiscoverySettling& rules,
                                          std::chrono::steady_clock::time_point since);
  // Waits up to `wait` for an endpoint of `topic`, then until discovery settles (at most 5 s
  // more), so that the topic's other endpoints show as well.
  struct TopicWatch {
    bool found = false;    // an endpoint of the topic was discovered
    bool settled = false;  // and discovery settled; if not, endpoints may be missing
  };
  TopicWatch WatchTopic(const std::string& topic, std::chrono::milliseconds wait);
  // Whether any participant other than our own was discovered.
  bool AnyParticipant() const;
  // The discovery protocol the participant runs, e.g. "SIMPLE" or "SUPER_CLIENT".
  std::string DiscoveryProtocol() const;

  // A topic of `type_name` (a type of the IDL registry, registered on first use) in the
  // participant; the caller deletes it. A participant holds one topic per name.
  runtime::Expected<eprosima::fastdds::dds::Topic*> CreateTopic(const std::string& topic,
                                                                const std::string& type_name);

  int domain() const { return domain_; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }

 private:
  explicit DiscoveryWatcher(int domain) : domain_(domain) {}
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  bool IsOwn(const eprosima::fastrtps::rtps::GUID_t& guid) const;
  void Update(bool removed, DiscoveredEndpoint endpoint, const std::string& participant_key);

  int domain_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::chrono::steady_clock::time_point> last_change_;
  std::map<std::string, std::string> participant_names_;  // guid prefix -> name
  std::map<std::string, std::pair<std::string, DiscoveredEndpoint>>
      endpoints_;  // guid -> (prefix, e)
};

}  // namespace activedoor::tools
