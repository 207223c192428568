// The DDS entities one transport owns, shared by the transport and its ports so that a port may
// outlive the transport object.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "activedoor/runtime/fastdds_transport.h"

namespace activedoor::runtime::fastdds {

class Participant {
 public:
  static Expected<std::shared_ptr<Participant>> Create(const FastDdsOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) = delete;
  Participant& operator=(Participant&&) = delete;

  // The topic named spec.topic, created (and its type registered) on first use. An existing
  // topic of another type is an error.
  Expected<eprosima::fastdds::dds::Topic*> FindOrCreateTopic(const TopicSpec& spec);

  // Every reader and writer of the participant with its current match count.
  std::vector<EndpointMatch> Endpoints() const;

  const Clock* source_clock() const { return source_clock_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  Participant() = default;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  const Clock* source_clock_ = nullptr;
  std::mutex mutex_;  // guards topics_ and type registration
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
};

Expected<std::unique_ptr<WriterPort>> CreateWriter(std::shared_ptr<Participant> participant,
                                                   const TopicSpec& spec);
Expected<std::unique_ptr<ReaderPort>> CreateReader(std::shared_ptr<Participant> participant,
                                                   const TopicSpec& spec, ReaderListener& listener);

}  // namespace activedoor::runtime::fastdds
