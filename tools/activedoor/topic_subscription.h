// A reader on a discovered topic, typed through the IDL registry, for `echo` and `hz`.
#pragma once

#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "activedoor/runtime/result.h"
#include "activedoor/runtime/topic_type.h"
#include "topic_discovery.h"

namespace activedoor::tools {

// One sample as the reader took it.
struct ReceivedSample {
  const void* data;  // valid during the callback only
  // When the writer wrote it, on the writer's system clock; none if the writer did not say.
  std::optional<std::chrono::nanoseconds> source_time;
  std::string writer;  // tells the writers of a topic apart (not readable text)
};

struct SubscriptionOptions {
  // Whether a transient-local writer's history arrives too (echo: the latest state at once).
  // Without it the reader is volatile, and a writer sends it only what it writes from then on.
  bool history = true;
};

class TopicSubscription final : private eprosima::fastdds::dds::DataReaderListener {
 public:
  // Called on a Fast DDS thread.
  using SampleCallback =
      std::function<void(const runtime::TopicType& type, const ReceivedSample& sample)>;

  // Waits up to `wait` for a writer of `topic` (an endpoint of any kind is enough to learn the
  // type), then reads with the reliability every discovered writer offers and in every
  // partition they write in. Errors name the topic or the unknown type.
  static runtime::Expected<std::unique_ptr<TopicSubscription>> Create(
      DiscoveryWatcher& watcher, const std::string& topic, std::chrono::milliseconds wait,
      SubscriptionOptions options, SampleCallback callback);
  ~TopicSubscription() override;  // no callback runs after it returns
  TopicSubscription(const TopicSubscription&) = delete;
  TopicSubscription& operator=(const TopicSubscription&) = delete;

 private:
  TopicSubscription(DiscoveryWatcher& watcher, const runtime::TopicType& type,
                    SampleCallback callback);
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

  DiscoveryWatcher& watcher_;
  const runtime::TopicType& type_;
  SampleCallback callback_;
  void* sample_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;  // in the writers' partitions
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::mutex callback_mutex_;
  bool active_ = true;
};

}  // namespace activedoor::tools
