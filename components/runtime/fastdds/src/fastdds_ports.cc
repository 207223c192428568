// WriterPort and ReaderPort over a DataWriter / DataReader of the transport's participant.
#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>

#include "activedoor/runtime/logger.h"
#include "fastdds_participant.h"
#include "fastdds_qos.h"

namespace activedoor::runtime::fastdds {
namespace dds = eprosima::fastdds::dds;
namespace {

using eprosima::fastrtps::types::ReturnCode_t;

void WarnIncompatibleOnce(std::atomic<bool>& warned, const char* endpoint, const TopicSpec& spec,
                          dds::QosPolicyId_t policy) {
  if (warned.exchange(true)) return;
  Logger("fastdds").Warn(std::string(endpoint) + " of topic '" + spec.topic + "' (owner '" +
                         spec.owner + "') does not match a peer: incompatible " +
                         PolicyName(policy) + " QoS");
}

class Writer final : public WriterPort, private dds::DataWriterListener {
 public:
  static Expected<std::unique_ptr<WriterPort>> Create(std::shared_ptr<Participant> participant,
                                                      const TopicSpec& spec) {
    auto topic = participant->FindOrCreateTopic(spec);
    if (!topic) return Error{topic.message()};
    std::unique_ptr<Writer> w(new Writer(std::move(participant), spec));
    dds::Publisher* pub = w->participant_->publisher();
    w->writer_ =
        pub->create_datawriter(*topic, ToWriterQos(spec, pub->get_default_datawriter_qos()),
                               w.get(), dds::StatusMask::offered_incompatible_qos());
    if (w->writer_ == nullptr) {
      return Error{"fastdds: cannot create writer for topic '" + spec.topic +
                   "': Fast DDS rejected the QoS of profile '" + spec.qos.name + "'"};
    }
    return std::unique_ptr<WriterPort>(std::move(w));
  }

  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() override {
    if (writer_ == nullptr) return;
    writer_->set_listener(nullptr);
    participant_->publisher()->delete_datawriter(writer_);
  }

  Status Write(const void* sample) override {
    // DataWriter::write does not modify the sample; its signature is just not const.
    if (const Clock* clock = participant_->source_clock()) {
      const std::int64_t ns = clock->Now().count();
      const eprosima::fastrtps::Time_t stamp(static_cast<std::int32_t>(ns / 1'000'000'000),
                                             static_cast<std::uint32_t>(ns % 1'000'000'000));
      if (writer_->write_w_timestamp(const_cast<void*>(sample), dds::HANDLE_NIL, stamp) ==
          ReturnCode_t::RETCODE_OK) {
        return Status::Ok();
      }
    } else if (writer_->write(const_cast<void*>(sample))) {
      return Status::Ok();
    }
    return Error{"fastdds: write on topic '" + spec_.topic + "' failed"};
  }

 private:
  Writer(std::shared_ptr<Participant> participant, const TopicSpec& spec)
      : participant_(std::move(participant)), spec_(spec) {}

  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& status) override {
    WarnIncompatibleOnce(warned_incompatible_, "writer", spec_, status.last_policy_id);
  }

  std::shared_ptr<Participant> participant_;
  TopicSpec spec_;
  dds::DataWriter* writer_ = nullptr;
  std::atomic<bool> warned_incompatible_{false};
};

class Reader final : public ReaderPort, private dds::DataReaderListener {
 public:
  static Expected<std::unique_ptr<ReaderPort>> Create(std::shared_ptr<Participant> participant,
                                                      const TopicSpec& spec,
                                                      ReaderListener& listener) {
    auto topic = participant->FindOrCreateTopic(spec);
    if (!topic) return Error{topic.message()};
    std::unique_ptr<Reader> r(new Reader(std::move(participant), spec, listener));
    dds::Subscriber* sub = r->participant_->subscriber();
    dds::StatusMask mask = dds::StatusMask::data_available();
    mask << dds::StatusMask::requested_deadline_missed() << dds::StatusMask::liveliness_changed()
         << dds::StatusMask::requested_incompatible_qos();
    r->reader_ = sub->create_datareader(
        *topic, ToReaderQos(spec, sub->get_default_datareader_qos()), r.get(), mask);
    if (r->reader_ == nullptr) {
      return Error{"fastdds: cannot create reader for topic '" + spec.topic +
                   "': Fast DDS rejected the QoS of profile '" + spec.qos.name + "'"};
    }
    return std::unique_ptr<ReaderPort>(std::move(r));
  }

  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() override {
    {
      // Waits for a callback in progress; none calls the listener after this block.
      std::lock_guard lock(callback_mutex_);
      active_ = false;
    }
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      participant_->subscriber()->delete_datareader(reader_);
    }
    spec_.type->destroy(sample_);
  }

 private:
  Reader(std::shared_ptr<Participant> participant, const TopicSpec& spec, ReaderListener& listener)
      : participant_(std::move(participant)),
        spec_(spec),
        listener_(listener),
        sample_(spec.type->create()) {}

  // Callbacks use the DataReader they are given: they may run before create_datareader returns.
  // A listener that writes this reader's own topic (the state machine reads and writes
  // component_health) brings this call back on the same thread, inside its Write: the nested
  // call leaves its sample in the reader, and the loop below takes it once the listener returns.
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard lock(callback_mutex_);
    if (taking_) return;
    taking_ = true;
    dds::SampleInfo info;
    while (active_ && reader->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (!spec_.door.empty() && own_door_ == dds::HANDLE_NIL &&
          spec_.type->door(sample_) == spec_.door) {
        own_door_ = info.instance_handle;
      }
      listener_.OnSampleAt(sample_, Time(info.source_timestamp.to_ns()));
    }
    taking_ = false;
  }

  // DDS watches the deadline per instance, that is per door: a silent foreign door is not a
  // miss of this reader's door. The total counts only this door's misses.
  void on_requested_deadline_missed(
      dds::DataReader*, const eprosima::fastrtps::RequestedDeadlineMissedStatus& status) override {
    std::lock_guard lock(callback_mutex_);
    if (!active_) return;
    if (!spec_.door.empty() && status.last_instance_handle != own_door_) return;
    listener_.OnDeadlineMissed(++own_deadline_misses_);
  }

  void on_liveliness_changed(dds::DataReader*,
                             const eprosima::fastrtps::LivelinessChangedStatus& status) override {
    std::lock_guard lock(callback_mutex_);
    if (active_) {
      listener_.OnLivelinessChanged(status.alive_count, status.not_alive_count_change > 0);
    }
  }

  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& status) override {
    WarnIncompatibleOnce(warned_incompatible_, "reader", spec_, status.last_policy_id);
  }

  std::shared_ptr<Participant> participant_;
  TopicSpec spec_;
  ReaderListener& listener_;
  void* sample_;  // reused for every take: no allocation per sample
  dds::DataReader* reader_ = nullptr;
  dds::InstanceHandle_t own_door_ = dds::HANDLE_NIL;  // the instance of spec_.door, once seen
  std::uint32_t own_deadline_misses_ = 0;
  // Recursive: every callback may come back on its own thread through a listener's Write.
  std::recursive_mutex callback_mutex_;
  bool active_ = true;
  bool taking_ = false;  // on_data_available is in its loop (on the thread holding the mutex)
  std::atomic<bool> warned_incompatible_{false};
};

}  // namespace

Expected<std::unique_ptr<WriterPort>> CreateWriter(std::shared_ptr<Participant> participant,
                                                   const TopicSpec& spec) {
  return Writer::Create(std::move(participant), spec);
}

Expected<std::unique_ptr<ReaderPort>> CreateReader(std::shared_ptr<Participant> participant,
                                                   const TopicSpec& spec,
                                                   ReaderListener& listener) {
  return Reader::Create(std::move(participant), spec, listener);
}

}  // namespace activedoor::runtime::fastdds
