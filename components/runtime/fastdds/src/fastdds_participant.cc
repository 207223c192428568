#include "fastdds_participant.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <mutex>

#include "activedoor/msg/fastdds_type_support.h"
#include "activedoor/runtime/logger.h"
#include "fastdds_qos.h"
#include "zombie_segments.h"

namespace activedoor::runtime::fastdds {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// See FastDdsOptions::shared_memory: on a simulated clock shared by processes, UDP only.
bool UsesSharedMemory(const FastDdsOptions& options) {
  return options.shared_memory && options.source_clock == nullptr;
}

// Once per process, before its first shared-memory participant (see zombie_segments.h).
void RemoveZombieSegmentsOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (const int n = RemoveZombieSegments(); n > 0) {
      Logger("fastdds").Info("removed " + std::to_string(n) +
                             " shared-memory segment(s) of Fast DDS processes that died");
    }
  });
}

}  // namespace

Expected<std::shared_ptr<Participant>> Participant::Create(const FastDdsOptions& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  factory->load_profiles();  // FASTRTPS_DEFAULT_PROFILES_FILE, before the defaults are read
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options.participant_name.empty() ? "activedoor" : options.participant_name);
  // See FastDdsOptions::participant_lease: announcements every third of it, so that two may
  // be lost before the peers drop this participant. A lease an XML profile sets stays.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  const dds::DomainParticipantQos library_qos;  // Fast DDS's own defaults, without XML
  const auto& library_default = library_qos.wire_protocol().builtin.discovery_config;
  if (discovery.leaseDuration == library_default.leaseDuration &&
      discovery.leaseDuration_announcementperiod ==
          library_default.leaseDuration_announcementperiod) {
    discovery.leaseDuration = ToDuration(options.participant_lease);
    discovery.leaseDuration_announcementperiod = ToDuration(options.participant_lease / 3);
  }
  // See FastDdsOptions::shared_memory. Transports an XML profile names (e.g. TCP to a discovery
  // server) are the user's choice and stay. The builtin transports are shared memory and UDPv4;
  // Fast DDS sends to a peer on this host through the first and to others through the second.
  const bool shared_memory = UsesSharedMemory(options);
  if (shared_memory && qos.transport().use_builtin_transports) RemoveZombieSegmentsOnce();
  if (!shared_memory && qos.transport().use_builtin_transports) {
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }

  std::shared_ptr<Participant> p(new Participant);
  p->source_clock_ = options.source_clock;
  p->participant_ =
      factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos);
  if (p->participant_ == nullptr) {
    return Error{"fastdds: cannot create participant '" + qos.name().to_string() + "' on domain " +
                 std::to_string(options.domain_id)};
  }
  p->publisher_ = p->participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  p->subscriber_ = p->participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (p->publisher_ == nullptr || p->subscriber_ == nullptr) {
    return Error{"fastdds: cannot create publisher/subscriber on domain " +
                 std::to_string(options.domain_id)};
  }
  return p;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  // Ports hold a reference to this object, so all readers and writers are gone by now.
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Expected<dds::Topic*> Participant::FindOrCreateTopic(const TopicSpec& spec) {
  const std::string where = "fastdds: topic '" + spec.topic + "'";
  if (spec.type == nullptr) return Error{where + ": no topic type given"};
  const std::string type_name(spec.type->name);

  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(spec.topic); it != topics_.end()) {
    if (it->second->get_type_name() != type_name) {
      return Error{where + " already has type '" + it->second->get_type_name() +
                   "', cannot use it with type '" + type_name + "'"};
    }
    return it->second;
  }
  if (participant_->find_type(type_name).empty()) {
    dds::TopicDataType* data_type = msg::CreateFastDdsTopicDataType(type_name);
    if (data_type == nullptr) {
      return Error{where + ": type '" + type_name + "' has no Fast DDS type support"};
    }
    dds::TypeSupport support(data_type);  // owns data_type from here on
    if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      return Error{where + ": cannot register type '" + type_name + "'"};
    }
  }
  dds::Topic* topic = participant_->create_topic(spec.topic, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return Error{where + ": cannot create topic of type '" + type_name + "'"};
  topics_.emplace(spec.topic, topic);
  return topic;
}

std::vector<EndpointMatch> Participant::Endpoints() const {
  auto qos_of = [](const auto& qos, EndpointMatch& e) {
    e.reliability = qos.reliability().kind == dds::RELIABLE_RELIABILITY_QOS
                        ? Reliability::kReliable
                        : Reliability::kBestEffort;
    e.durability = qos.durability().kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS
                       ? Durability::kTransientLocal
                       : Durability::kVolatile;
  };
  std::vector<EndpointMatch> endpoints;
  std::vector<dds::DataWriter*> writers;
  publisher_->get_datawriters(writers);
  for (dds::DataWriter* w : writers) {
    EndpointMatch e{w->get_topic()->get_name(), false};
    qos_of(w->get_qos(), e);
    dds::PublicationMatchedStatus status;
    w->get_publication_matched_status(status);
    e.matched = status.current_count;
    endpoints.push_back(std::move(e));
  }
  std::vector<dds::DataReader*> readers;
  subscriber_->get_datareaders(readers);
  for (dds::DataReader* r : readers) {
    EndpointMatch e{r->get_topicdescription()->get_name(), true};
    qos_of(r->get_qos(), e);
    dds::SubscriptionMatchedStatus status;
    r->get_subscription_matched_status(status);
    e.matched = status.current_count;
    endpoints.push_back(std::move(e));
  }
  return endpoints;
}

namespace {

class FastDdsTransport final : public Transport {
 public:
  explicit FastDdsTransport(std::shared_ptr<Participant> participant)
      : participant_(std::move(participant)) {}

  std::string_view name() const override { return "fastdds"; }
  Expected<std::unique_ptr<WriterPort>> CreateWriter(const TopicSpec& spec) override {
    return fastdds::CreateWriter(participant_, spec);
  }
  Expected<std::unique_ptr<ReaderPort>> CreateReader(const TopicSpec& spec,
                                                     ReaderListener& listener) override {
    return fastdds::CreateReader(participant_, spec, listener);
  }
  std::vector<EndpointMatch> Endpoints() const override { return participant_->Endpoints(); }
  // Fast DDS threads, and with intraprocess delivery the writer's thread inside Write.
  bool calls_listeners_on_own_threads() const override { return true; }

 private:
  std::shared_ptr<Participant> participant_;
};

}  // namespace
}  // namespace activedoor::runtime::fastdds

namespace activedoor::runtime {

Expected<std::unique_ptr<Transport>> CreateFastDdsTransport(const FastDdsOptions& options) {
  auto participant = fastdds::Participant::Create(options);
  if (!participant) return Error{participant.message()};
  return std::unique_ptr<Transport>(
      std::make_unique<fastdds::FastDdsTransport>(std::move(*participant)));
}

}  // namespace activedoor::runtime
