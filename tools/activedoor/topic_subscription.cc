#include "topic_subscription.h"

#include <algorithm>
#include <cstdint>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

namespace activedoor::tools {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Every partition a writer of the topic writes in; "" stands for the default partition, so a
// subscriber in all of them matches writers in the default partition as well.
std::vector<std::string> WriterPartitions(const std::vector<DiscoveredEndpoint>& writers) {
  std::vector<std::string> all;
  for (const DiscoveredEndpoint& w : writers) {
    if (w.partitions.empty()) all.push_back("");
    all.insert(all.end(), w.partitions.begin(), w.partitions.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (all == std::vector<std::string>{""}) all.clear();  // the default partition only
  return all;
}

}  // namespace

runtime::Expected<std::unique_ptr<TopicSubscription>> TopicSubscription::Create(
    DiscoveryWatcher& watcher, const std::string& topic, std::chrono::milliseconds wait,
    SubscriptionOptions options, SampleCallback callback) {
  const std::string where = "topic '" + topic + "'";
  if (!watcher.WaitFor(topic, /*writer=*/true, wait) &&
      !watcher.WaitFor(topic, /*writer=*/false, std::chrono::milliseconds(0))) {
    return runtime::Error{where + ": not found on domain " + std::to_string(watcher.domain()) +
                          " (waited " + std::to_string(wait.count()) +
                          " ms, discovery: " + watcher.DiscoveryProtocol() + ")"};
  }
  // The weakest reliability and durability any writer offers match them all.
  std::string type_name;
  bool reliable = true, transient_local = options.history;
  int depth = 1;
  std::vector<DiscoveredEndpoint> writers;
  for (DiscoveredEndpoint& e : watcher.Endpoints()) {
    if (e.topic != topic) continue;
    if (type_name.empty() || e.is_writer) type_name = e.type_name;
    if (!e.is_writer) continue;
    reliable &= e.qos.reliability == runtime::Reliability::kReliable;
    transient_local &= e.qos.durability == runtime::Durability::kTransientLocal;
    depth = std::max(depth, e.qos.depth);
    writers.push_back(std::move(e));
  }
  if (writers.empty()) reliable = transient_local = false;  // matches whichever writer comes

  const runtime::TopicType* type = runtime::FindTopicType(type_name);
  if (type == nullptr) {
    return runtime::Error{where + " has type '" + type_name +
                          "', which is not in this build's IDL type registry"};
  }
  std::unique_ptr<TopicSubscription> s(new TopicSubscription(watcher, *type, std::move(callback)));
  auto dds_topic = watcher.CreateTopic(topic, type_name);
  if (!dds_topic) return runtime::Error{dds_topic.message()};
  s->topic_ = *dds_topic;

  dds::DomainParticipant* participant = watcher.participant();
  dds::SubscriberQos subscriber_qos = participant->get_default_subscriber_qos();
  for (const std::string& name : WriterPartitions(writers)) {
    subscriber_qos.partition().push_back(name.c_str());
  }
  s->subscriber_ = participant->create_subscriber(subscriber_qos);
  if (s->subscriber_ == nullptr) return runtime::Error{where + ": cannot create a subscriber"};

  dds::DataReaderQos qos = s->subscriber_->get_default_datareader_qos();
  qos.reliability().kind =
      reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = std::max(depth, 16);
  qos.resource_limits().max_instances = 32;
  qos.resource_limits().max_samples_per_instance = qos.history().depth;
  qos.resource_limits().max_samples = 32 * qos.history().depth;
  s->reader_ =
      s->subscriber_->create_datareader(s->topic_, qos, s.get(), dds::StatusMask::data_available());
  if (s->reader_ == nullptr) return runtime::Error{where + ": cannot create a reader"};
  return s;
}

TopicSubscription::TopicSubscription(DiscoveryWatcher& watcher, const runtime::TopicType& type,
                                     SampleCallback callback)
    : watcher_(watcher), type_(type), callback_(std::move(callback)), sample_(type.create()) {}

TopicSubscription::~TopicSubscription() {
  {
    std::lock_guard lock(callback_mutex_);
    active_ = false;
  }
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  if (subscriber_ != nullptr) watcher_.participant()->delete_subscriber(subscriber_);
  if (topic_ != nullptr) watcher_.participant()->delete_topic(topic_);
  type_.destroy(sample_);
}

void TopicSubscription::on_data_available(dds::DataReader* reader) {
  std::lock_guard lock(callback_mutex_);
  dds::SampleInfo info;
  while (active_ && reader->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    ReceivedSample received{sample_, std::nullopt, {}};
    // Zero or negative (c_TimeInvalid): the writer sent no timestamp.
    if (const std::int64_t ns = info.source_timestamp.to_ns(); ns > 0) {
      received.source_time = std::chrono::nanoseconds(ns);
    }
    for (std::size_t i = 0; i < 16; ++i) {  // the writer's GUID
      received.writer.push_back(static_cast<char>(info.publication_handle.value[i]));
    }
    callback_(type_, received);
  }
}

}  // namespace activedoor::tools
