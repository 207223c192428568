#include "topic_discovery.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/transport/TCPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <sstream>

#include "activedoor/msg/fastdds_type_support.h"
#include "topic_subcommands.h"

namespace activedoor::tools {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::types::ReturnCode_t;
namespace {

template <class T>
std::string Text(const T& guid_part) {
  std::ostringstream s;
  s << guid_part;
  return s.str();
}

runtime::Duration FromDuration(const eprosima::fastrtps::Duration_t& d) {
  return d.is_infinite() ? runtime::Duration{0} : runtime::Duration{d.to_ns()};
}

const char* DurabilityName(dds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case dds::VOLATILE_DURABILITY_QOS:
      return "volatile";
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "transient_local";
    case dds::TRANSIENT_DURABILITY_QOS:
      return "transient";
    default:
      return "persistent";
  }
}

// Writer and reader QoS share these policies (fastdds::dds::WriterQos / ReaderQos).
template <class Qos>
DiscoveredEndpoint FromQos(const Qos& qos, const std::string& topic, const std::string& type) {
  DiscoveredEndpoint e;
  e.topic = topic;
  e.type_name = type;
  const auto& data = qos.m_userData.data_vec();
  e.user_data = runtime::DecodeEndpointUserData(
      std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
  e.qos.name = "discovered";
  e.qos.reliability = qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS
                          ? runtime::Reliability::kReliable
                          : runtime::Reliability::kBestEffort;
  // TRANSIENT and PERSISTENT offer at least what TRANSIENT_LOCAL does.
  e.qos.durability = qos.m_durability.kind == dds::VOLATILE_DURABILITY_QOS
                         ? runtime::Durability::kVolatile
                         : runtime::Durability::kTransientLocal;
  e.durability_name = DurabilityName(qos.m_durability.kind);
  e.qos.depth = e.user_data.depth;
  e.qos.deadline = FromDuration(qos.m_deadline.period);
  e.qos.liveliness_lease = FromDuration(qos.m_liveliness.lease_duration);
  e.liveliness_kind = static_cast<int>(qos.m_liveliness.kind);
  e.partitions = qos.m_partition.names();
  return e;
}

// The discovery servers this process is configured for, from an XML profile (CLIENT, or
// SUPER_CLIENT already) or from ROS_DISCOVERY_SERVER; the participant then joins them as a
// SUPER_CLIENT. Fast DDS applies ROS_DISCOVERY_SERVER itself only to SIMPLE participants and
// makes them plain clients, so the tool reads it here, as Fast DDS does, including TCP.
void JoinDiscoveryServerAsSuperClient(dds::DomainParticipantQos& qos) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  if (discovery.discoveryProtocol == rtps::DiscoveryProtocol_t::SIMPLE) {
    rtps::RemoteServerList_t servers;
    if (!rtps::load_environment_server_info(servers) || servers.empty()) return;
    discovery.m_DiscoveryServers = servers;
    const bool tcp = std::any_of(servers.begin(), servers.end(), [](const auto& server) {
      return server.template requires_transport<LOCATOR_KIND_TCPv4>();
    });
    if (tcp) {
      auto descriptor = std::make_shared<eprosima::fastdds::rtps::TCPv4TransportDescriptor>();
      descriptor->add_listener_port(0);
      qos.transport().user_transports.push_back(descriptor);
    }
  } else if (discovery.discoveryProtocol != rtps::DiscoveryProtocol_t::CLIENT) {
    return;  // SERVER, BACKUP or SUPER_CLIENT: as configured
  }
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::SUPER_CLIENT;
}

}  // namespace

runtime::Expected<std::unique_ptr<DiscoveryWatcher>> DiscoveryWatcher::Create(int domain) {
  std::unique_ptr<DiscoveryWatcher> w(new DiscoveryWatcher(domain));
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Before the default QoS is read: the XML profiles' default participant profile sets it.
  factory->load_profiles();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name("activedoor-topic");
  // UDPv4 only, as the runtime's participants (FastDdsOptions::shared_memory): a tool must not
  // hang on exit because a component it watched was killed. Transports a profile names stay.
  if (qos.transport().use_builtin_transports && qos.transport().user_transports.empty()) {
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  JoinDiscoveryServerAsSuperClient(qos);
  w->participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain), qos, w.get(),
                                                dds::StatusMask::none());
  if (w->participant_ == nullptr) {
    return runtime::Error{"cannot create a Fast DDS participant on domain " +
                          std::to_string(domain)};
  }
  return w;
}

DiscoveryWatcher::~DiscoveryWatcher() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

runtime::Expected<dds::Topic*> DiscoveryWatcher::CreateTopic(const std::string& topic,
                                                             const std::string& type_name) {
  const std::string where = "topic '" + topic + "'";
  if (participant_->find_type(type_name).empty()) {
    dds::TopicDataType* data_type = msg::CreateFastDdsTopicDataType(type_name);
    if (data_type == nullptr) {
      return runtime::Error{where + ": type '" + type_name + "' has no Fast DDS type support"};
    }
    // TypeSupport owns data_type from here on.
    if (dds::TypeSupport(data_type).register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      return runtime::Error{where + ": cannot register type '" + type_name + "'"};
    }
  }
  dds::Topic* created = participant_->create_topic(topic, type_name, dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) return runtime::Error{where + ": cannot create the topic"};
  return created;
}

bool DiscoveryWatcher::IsOwn(const rtps::GUID_t& guid) const {
  return participant_ != nullptr && guid.guidPrefix == participant_->guid().guidPrefix;
}

void DiscoveryWatcher::on_participant_discovery(dds::DomainParticipant*,
                                                rtps::ParticipantDiscoveryInfo&& info) {
  const std::string key = Text(info.info.m_guid.guidPrefix);
  std::lock_guard lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    participant_names_.erase(key);
    std::erase_if(endpoints_, [&](const auto& kv) { return kv.second.first == key; });
  } else {
    participant_names_[key] = info.info.m_participantName.to_string();
  }
  last_change_ = std::chrono::steady_clock::now();
  changed_.notify_all();
}

void DiscoveryWatcher::on_publisher_discovery(dds::DomainParticipant*,
                                              rtps::WriterDiscoveryInfo&& info) {
  if (IsOwn(info.info.guid())) return;
  DiscoveredEndpoint e =
      FromQos(info.info.m_qos, info.info.topicName().to_string(), info.info.typeName().to_string());
  e.is_writer = true;
  e.guid = Text(info.info.guid());
  Update(info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER, std::move(e),
         Text(info.info.guid().guidPrefix));
}

void DiscoveryWatcher::on_subscriber_discovery(dds::DomainParticipant*,
                                               rtps::ReaderDiscoveryInfo&& info) {
  if (IsOwn(info.info.guid())) return;
  DiscoveredEndpoint e =
      FromQos(info.info.m_qos, info.info.topicName().to_string(), info.info.typeName().to_string());
  e.guid = Text(info.info.guid());
  Update(info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER, std::move(e),
         Text(info.info.guid().guidPrefix));
}

void DiscoveryWatcher::Update(bool removed, DiscoveredEndpoint endpoint,
                              const std::string& participant_key) {
  std::lock_guard lock(mutex_);
  if (removed) {
    endpoints_.erase(endpoint.guid);
  } else {
    std::string guid = endpoint.guid;
    endpoints_[guid] = {participant_key, std::move(endpoint)};
  }
  last_change_ = std::chrono::steady_clock::now();
  changed_.notify_all();
}

std::vector<DiscoveredEndpoint> DiscoveryWatcher::Endpoints() const {
  std::vector<DiscoveredEndpoint> all;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [guid, entry] : endpoints_) {
      DiscoveredEndpoint e = entry.second;
      auto name = participant_names_.find(entry.first);
      e.participant = name == participant_names_.end() ? "?" : name->second;
      all.push_back(std::move(e));
    }
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return std::tie(a.topic, b.is_writer, a.guid) < std::tie(b.topic, a.is_writer, b.guid);
  });
  return all;
}

bool DiscoveryWatcher::WaitFor(const std::string& topic, bool writer,
                               std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] {
    return std::any_of(endpoints_.begin(), endpoints_.end(), [&](const auto& kv) {
      return kv.second.second.topic == topic && (!writer || kv.second.second.is_writer);
    });
  });
}

DiscoverySettling::State DiscoveryWatcher::WaitForSettled(
    const DiscoverySettling& rules, std::chrono::steady_clock::time_point since) {
  using std::chrono::duration_cast;
  using std::chrono::milliseconds;
  std::unique_lock lock(mutex_);
  for (;;) {
    const auto elapsed = duration_cast<milliseconds>(std::chrono::steady_clock::now() - since);
    std::optional<milliseconds> last;
    if (last_change_) last = duration_cast<milliseconds>(*last_change_ - since);
    const auto state = rules.At(elapsed, last);
    if (state != DiscoverySettling::State::kWatching) return state;
    if (topic_interrupted) return state;
    // A change only moves the next check later, so waking on it is not needed; SIGINT is
    // noticed within 100 ms.
    changed_.wait_for(lock, std::min(rules.NextCheck(elapsed, last), milliseconds(100)));
  }
}

DiscoveryWatcher::TopicWatch DiscoveryWatcher::WatchTopic(const std::string& topic,
                                                          std::chrono::milliseconds wait) {
  constexpr std::chrono::milliseconds kSettleAfterFound{5000};
  const auto start = std::chrono::steady_clock::now();
  TopicWatch watch;
  watch.found = WaitFor(topic, /*writer=*/false, wait);
  if (!watch.found) return watch;
  DiscoverySettling rules;
  rules.maximum = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::steady_clock::now() - start) +
                  kSettleAfterFound;
  watch.settled = WaitForSettled(rules, start) == DiscoverySettling::State::kSettled;
  return watch;
}

bool DiscoveryWatcher::AnyParticipant() const {
  std::lock_guard lock(mutex_);
  return !participant_names_.empty();
}

std::string DiscoveryWatcher::DiscoveryProtocol() const {
  const auto& discovery = participant_->get_qos().wire_protocol().builtin.discovery_config;
  switch (discovery.discoveryProtocol) {
    case rtps::DiscoveryProtocol_t::SIMPLE:
      return "SIMPLE";
    case rtps::DiscoveryProtocol_t::CLIENT:
      return "CLIENT of " + std::to_string(discovery.m_DiscoveryServers.size()) + " server(s)";
    case rtps::DiscoveryProtocol_t::SUPER_CLIENT:
      return "SUPER_CLIENT of " + std::to_string(discovery.m_DiscoveryServers.size()) +
             " server(s)";
    case rtps::DiscoveryProtocol_t::SERVER:
      return "SERVER";
    case rtps::DiscoveryProtocol_t::BACKUP:
      return "BACKUP";
    default:
      return "NONE";
  }
}

}  // namespace activedoor::tools
