// MeasureRawFastDds: Fast DDS DCPS API directly, no runtime in the path.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <atomic>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>
#include <thread>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/actuatorPubSubTypes.h"
#include "latency_common.h"

namespace activedoor::bench {
namespace dds = eprosima::fastdds::dds;
namespace {

constexpr const char* kTopic = "bench_raw_actuator_command";

std::uint64_t SteadyNowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

// The "control" profile of runtime::QosTable::Defaults(), spelled out in Fast DDS terms.
template <class Qos>
void ControlQos(Qos& qos, Liveliness liveliness) {
  qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.deadline().period = eprosima::fastrtps::Duration_t(0, 20'000'000);
  qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(0, 500'000'000);
  if (liveliness == Liveliness::kManualByTopic) {
    qos.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  } else {
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(0, 166'000'000);
  }
}

// A participant with the benchmark's topic; everything is deleted with it.
class RawParticipant {
 public:
  RawParticipant(int domain, bool shared_memory) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    factory->load_profiles();
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    if (!shared_memory) {  // UDPv4 only, as the runtime's shared-clock mode (FastDdsOptions)
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    }
    participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain), qos);
    if (participant_ == nullptr) return;
    dds::TypeSupport type(new msg::ActuatorCommandPubSubType());
    type.register_type(participant_);
    topic_ = participant_->create_topic(kTopic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  }
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;
  ~RawParticipant() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool ok() const { return topic_ != nullptr; }
  dds::DomainParticipant* get() const { return participant_; }
  dds::Topic* topic() const { return topic_; }

 private:
  dds::DomainParticipant* participant_ = nullptr;
  dds::Topic* topic_ = nullptr;
};

// Takes every sample and records its latency; storage is preallocated.
class LatencyListener final : public dds::DataReaderListener {
 public:
  explicit LatencyListener(int samples) : latencies_us_(static_cast<std::size_t>(samples), -1.0) {}
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      const std::uint64_t now = SteadyNowNs();
      if (!info.valid_data) continue;
      const long index = static_cast<long>(sample_.header().sequence_number()) - kWarmupSamples;
      if (index < 0 || index >= static_cast<long>(latencies_us_.size())) continue;
      latencies_us_[static_cast<std::size_t>(index)] =
          static_cast<double>(now - sample_.header().stamp_ns()) / 1000.0;
      ++received_;
    }
  }
  std::vector<double> Latencies() const {
    std::vector<double> got;
    for (double l : latencies_us_) {
      if (l >= 0) got.push_back(l);
    }
    return got;
  }
  int received() const { return received_; }

 private:
  msg::ActuatorCommand sample_;
  std::vector<double> latencies_us_;  // by sequence number - warmup, -1: not received
  std::atomic<int> received_{0};
};

}  // namespace

LatencyStats MeasureRawFastDds(int samples, int domain, bool shared_memory,
                               std::vector<double>* latencies_out, Liveliness liveliness) {
  RawParticipant participant(domain, shared_memory);
  if (!participant.ok()) {
    std::fprintf(stderr, "raw fastdds: cannot create participant/topic on domain %d\n", domain);
    return {};
  }
  LatencyListener listener(samples);
  dds::Subscriber* subscriber = participant.get()->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  ControlQos(qos, liveliness);
  dds::DataReader* reader = subscriber->create_datareader(participant.topic(), qos, &listener,
                                                          dds::StatusMask::data_available());
  if (reader == nullptr) {
    std::fprintf(stderr, "raw fastdds: cannot create reader\n");
    return {};
  }
  std::vector<std::string> args{
      "--role", "pub", "--domain", std::to_string(domain), "--samples", std::to_string(samples)};
  if (liveliness == Liveliness::kManualByTopic) {
    args.insert(args.end(), {"--liveliness", "manual"});
  }
  if (shared_memory) args.push_back("--shm");
  ChildProcess child = ChildProcess::SpawnSelf(args);
  const auto budget =
      std::chrono::milliseconds(samples + kWarmupSamples) + std::chrono::seconds(20);
  const int code = child.Wait(budget);
  if (code != 0) std::fprintf(stderr, "raw fastdds: publisher process failed (%d)\n", code);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the last samples in flight
  reader->set_listener(nullptr);
  subscriber->delete_datareader(reader);
  std::vector<double> latencies = listener.Latencies();
  if (latencies_out != nullptr)
    latencies_out->insert(latencies_out->end(), latencies.begin(), latencies.end());
  return Summarize(latencies);
}

int RunRawFastDdsPublisher(int samples, int domain, bool shared_memory, Liveliness liveliness) {
  RawParticipant participant(domain, shared_memory);
  if (!participant.ok()) return 1;
  dds::Publisher* publisher = participant.get()->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  ControlQos(qos, liveliness);
  dds::DataWriter* writer = publisher->create_datawriter(participant.topic(), qos);
  if (writer == nullptr) return 1;

  // Wait for the reader, then give its side of the match a moment as well.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  dds::PublicationMatchedStatus matched;
  while (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
         matched.current_count == 0) {
    if (std::chrono::steady_clock::now() > end) return 2;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  msg::ActuatorCommand command;
  command.header().door("front_left");
  command.mode(msg::ACTUATOR_MODE_TORQUE);
  command.source(msg::COMMAND_SOURCE_MOTION_CONTROL);
  command.torque({1.25});
  command.torque_limit({40.0});
  RatePacer pacer(kPublishPeriod);
  for (int i = 0; i < samples + kWarmupSamples; ++i) {
    pacer.Wait();
    command.header().sequence_number(static_cast<std::uint32_t>(i));
    command.header().stamp_ns(SteadyNowNs());
    writer->write(&command);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

}  // namespace activedoor::bench
