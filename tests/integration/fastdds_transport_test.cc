// The Fast DDS binding through the Transport interface only, and `activedoor topic` against it.
// Every test uses a domain of its own (61-69, 171-175), so ctest runs them in parallel.
//
// The binary doubles as the writer process of the SIGKILL test:
//   fastdds_transport_test --role=writer <domain> <topic>           (control QoS, 200 ms lease)
//   fastdds_transport_test --role=command-writer <domain> <topic>   (reliable, no lease)
// and of the shared-memory SIGKILL test, where the survivor is a process of its own as well, so
// that a hang or a crash of its teardown shows as its exit status:
//   fastdds_transport_test --role=shm-survivor <domain> <topic>
//   fastdds_transport_test --role=shm-peer <domain> <topic>      (writes <topic>, reads
//   <topic>_back)
#include "activedoor/runtime/fastdds_transport.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <utime.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/testing.h"
#include "child_process.h"
#include "topic_command_runner.h"
#include "zombie_segments.h"

namespace activedoor::testing {
namespace {

using namespace std::chrono_literals;
using runtime::Durability;
using runtime::QosProfile;
using runtime::Reliability;

constexpr std::string_view kCommandType = "activedoor::msg::ActuatorCommand";

const runtime::TopicType& CommandType() {
  const runtime::TopicType* type = runtime::FindTopicType(kCommandType);
  if (type == nullptr) throw std::runtime_error("ActuatorCommand is not in the type registry");
  return *type;
}

QosProfile Profile(Reliability r, Durability d, int depth, std::chrono::milliseconds deadline,
                   std::chrono::milliseconds lease) {
  return {"test", r, d, depth, deadline, lease};
}

// The "control" profile of QosTable::Defaults(), with a shorter lease for quick detection.
QosProfile ControlQos(std::chrono::milliseconds lease = 200ms) {
  return Profile(Reliability::kBestEffort, Durability::kVolatile, 1, 50ms, lease);
}

std::unique_ptr<runtime::Transport> MakeTransport(int domain, const std::string& name,
                                                  bool shared_memory = false) {
  runtime::FastDdsOptions options{domain, name};
  options.shared_memory = shared_memory;
  auto t = runtime::CreateFastDdsTransport(options);
  if (!t) throw std::runtime_error(t.message());
  return std::move(*t);
}

// An owned sample of a type-erased topic type.
class Sample {
 public:
  Sample(const runtime::TopicType& type, unsigned seed) : type_(type), data_(type.create()) {
    if (!msg::FillSample(type.name, data_, seed)) throw std::runtime_error("FillSample failed");
  }
  ~Sample() { type_.destroy(data_); }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  const void* get() const { return data_; }
  std::string Printed() const {
    std::ostringstream s;
    type_.print(s, data_, 0);
    return s.str();
  }

 private:
  const runtime::TopicType& type_;
  void* data_;
};

// Records everything a reader reports. Read its fields inside WaitFor() or Locked() only.
class RecordingListener final : public runtime::ReaderListener {
 public:
  explicit RecordingListener(const runtime::TopicType& topic_type)
      : type(topic_type), last(topic_type.create()) {}
  ~RecordingListener() { type.destroy(last); }
  RecordingListener(const RecordingListener&) = delete;
  RecordingListener& operator=(const RecordingListener&) = delete;

  void OnSample(const void* sample) override {
    std::lock_guard lock(mutex_);
    type.copy(sample, last);
    ++samples;
    sample_threads.push_back(std::this_thread::get_id());
    changed_.notify_all();
  }
  void OnDeadlineMissed(std::uint32_t total) override {
    std::lock_guard lock(mutex_);
    deadline_total = total;
    changed_.notify_all();
  }
  void OnLivelinessChanged(int alive_writers, bool lost) override {
    std::lock_guard lock(mutex_);
    alive = alive_writers;
    liveliness_lost |= lost;
    liveliness_at = std::chrono::steady_clock::now();
    changed_.notify_all();
  }

  template <class F>
  bool WaitFor(std::chrono::milliseconds limit, F done) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, limit, [&] { return done(*this); });
  }
  template <class F>
  auto Locked(F f) {
    std::lock_guard lock(mutex_);
    return f(*this);
  }

  const runtime::TopicType& type;
  void* last;
  int samples = 0;
  std::vector<std::thread::id> sample_threads;
  std::uint32_t deadline_total = 0;
  int alive = 0;
  bool liveliness_lost = false;
  std::chrono::steady_clock::time_point liveliness_at{};

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
};

// Writes `sample` every `period` from a thread of its own until destroyed.
class PeriodicWriter {
 public:
  PeriodicWriter(runtime::WriterPort& writer, const void* sample, std::chrono::milliseconds period)
      : thread_([&writer, sample, period, this] {
          while (!stop_) {
            (void)writer.Write(sample);
            std::this_thread::sleep_for(period);
          }
        }) {}
  PeriodicWriter(const PeriodicWriter&) = delete;
  PeriodicWriter& operator=(const PeriodicWriter&) = delete;
  ~PeriodicWriter() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

runtime::TopicSpec Spec(const std::string& topic, QosProfile qos, const std::string& owner) {
  return {topic, &CommandType(), std::move(qos), owner, {}};
}

TEST(FastDdsTransport, WriterToReaderDeliversGeneratedSampleUnchanged) {
  auto pub = MakeTransport(61, "pub");
  auto sub = MakeTransport(61, "sub");
  const auto qos = Profile(Reliability::kReliable, Durability::kVolatile, 4, 0ms, 0ms);
  RecordingListener listener(CommandType());
  auto reader = sub->CreateReader(Spec("exchange", qos, "test/sub"), listener);
  auto writer = pub->CreateWriter(Spec("exchange", qos, "test/pub"));
  ASSERT_TRUE(reader) << reader.message();
  ASSERT_TRUE(writer) << writer.message();

  Sample sample(CommandType(), 7);
  PeriodicWriter writing(**writer, sample.get(), 20ms);  // volatile: repeat until matched
  ASSERT_TRUE(listener.WaitFor(10s, [](auto& l) { return l.samples > 0; }));
  EXPECT_TRUE(listener.Locked([&](auto& l) { return CommandType().equal(l.last, sample.get()); }));
}

TEST(FastDdsTransport, ReaderInSameProcessIsCalledInsideWriteOnTheWritersThread) {
  // Intraprocess delivery is on: a reader of the same process gets the sample inside Write,
  // without the network. That is why the executor posts reader callbacks to its loop
  // (loop_delivery.h) instead of letting them take a component's mutex here.
  auto transport = MakeTransport(61, "both");
  const auto qos = Profile(Reliability::kReliable, Durability::kVolatile, 4, 0ms, 0ms);
  RecordingListener listener(CommandType());
  auto reader = transport->CreateReader(Spec("same_participant", qos, "test/sub"), listener);
  auto writer = transport->CreateWriter(Spec("same_participant", qos, "test/pub"));
  ASSERT_TRUE(reader && writer);
  Sample sample(CommandType(), 3);
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (listener.Locked([](auto& l) { return l.samples; }) == 0 &&
         std::chrono::steady_clock::now() < end) {
    ASSERT_TRUE((*writer)->Write(sample.get()).ok());
    std::this_thread::sleep_for(20ms);
  }
  listener.Locked([](auto& l) {
    ASSERT_GT(l.samples, 0);
    for (auto id : l.sample_threads) EXPECT_EQ(id, std::this_thread::get_id());
  });
}

// A component that reads a topic and writes it from the callback (the state machine reads and
// writes component_health) gets its own sample inside its Write, on the same thread, while
// the reader is still handing over the first one. That nested call once waited for the
// reader's own callback lock: the thread, and with it the component, hung for good.
class WritingBackListener final : public runtime::ReaderListener {
 public:
  explicit WritingBackListener(const runtime::TopicType& type)
      : type_(type), first_(type, 1), second_(type, 2) {}
  void SetWriter(runtime::WriterPort& writer) { writer_ = &writer; }

  void OnSample(const void* sample) override {
    std::lock_guard lock(mutex_);
    received_.push_back(type_.equal(sample, second_.get()) ? 2 : 1);
    if (received_.size() == 1) {
      mutex_.unlock();  // the nested delivery comes back into this listener
      const bool written = writer_->Write(second_.get()).ok();
      mutex_.lock();
      write_ok_ = written;
      first_unchanged_ = type_.equal(sample, first_.get());
    }
    changed_.notify_all();
  }
  void OnDeadlineMissed(std::uint32_t) override {}
  void OnLivelinessChanged(int, bool) override {}

  bool WaitForBoth(std::chrono::milliseconds limit) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, limit, [&] { return received_.size() >= 2; });
  }
  template <class F>
  auto Locked(F f) {
    std::lock_guard lock(mutex_);
    return f(received_, write_ok_, first_unchanged_);
  }

 private:
  const runtime::TopicType& type_;
  Sample first_;  // what the test writes first
  Sample second_;
  runtime::WriterPort* writer_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<int> received_;  // 1 or 2: which of the two samples came
  bool write_ok_ = false;
  bool first_unchanged_ = false;
};

TEST(FastDdsTransport, AListenerThatWritesItsOwnTopicGetsItsSampleAfterReturning) {
  auto transport = MakeTransport(175, "both");
  const auto qos = Profile(Reliability::kReliable, Durability::kVolatile, 4, 0ms, 0ms);
  WritingBackListener listener(CommandType());
  auto reader = transport->CreateReader(Spec("write_back", qos, "test/sub"), listener);
  auto writer = transport->CreateWriter(Spec("write_back", qos, "test/pub"));
  ASSERT_TRUE(reader && writer);
  listener.SetWriter(**writer);
  Sample first(CommandType(), 1);
  ASSERT_TRUE((*writer)->Write(first.get()).ok());  // delivered inside this Write
  ASSERT_TRUE(listener.WaitForBoth(10s));
  listener.Locked([](const std::vector<int>& received, bool write_ok, bool first_unchanged) {
    EXPECT_EQ(received, (std::vector<int>{1, 2}));
    EXPECT_TRUE(write_ok);
    EXPECT_TRUE(first_unchanged) << "the nested take overwrote the sample being handed over";
  });
}

TEST(FastDdsTransport, TopicNameReusedWithAnotherTypeIsAnError) {
  auto transport = MakeTransport(66, "types");
  const runtime::TopicType* other = runtime::FindTopicType("activedoor::msg::SensorFrame");
  ASSERT_NE(other, nullptr);
  auto first = transport->CreateWriter(Spec("shared_name", ControlQos(), "test/a"));
  ASSERT_TRUE(first) << first.message();
  auto second = transport->CreateWriter({"shared_name", other, ControlQos(), "test/b", {}});
  ASSERT_FALSE(second);
  EXPECT_NE(second.message().find("shared_name"), std::string::npos) << second.message();
  EXPECT_NE(second.message().find("SensorFrame"), std::string::npos) << second.message();
}

TEST(FastDdsTransport, DeadlineMissReportedWhenWriterStops) {
  auto pub = MakeTransport(62, "pub");
  auto sub = MakeTransport(62, "sub");
  RecordingListener listener(CommandType());
  auto reader = sub->CreateReader(Spec("deadline", ControlQos(), "test/sub"), listener);
  auto writer = pub->CreateWriter(Spec("deadline", ControlQos(), "test/pub"));
  ASSERT_TRUE(reader && writer);
  Sample sample(CommandType(), 1);
  std::uint32_t misses_while_writing = 0;
  {
    PeriodicWriter writing(**writer, sample.get(), 10ms);
    ASSERT_TRUE(listener.WaitFor(10s, [](auto& l) { return l.samples >= 5; }));
    misses_while_writing = listener.Locked([](auto& l) { return l.deadline_total; });
  }
  // Writer stopped: the 50 ms deadline lapses within a few periods.
  EXPECT_TRUE(
      listener.WaitFor(1s, [&](auto& l) { return l.deadline_total > misses_while_writing; }));
}

// DDS watches a deadline per instance, that is per door. A reader of one door counts the misses
// of its door only: another door falling silent is not its input lost, its own door is.
TEST(FastDdsTransport, AReaderOfOneDoorCountsTheDeadlineMissesOfThatDoorOnly) {
  auto pub = MakeTransport(174, "pub");
  auto sub = MakeTransport(174, "sub");
  RecordingListener own_door(CommandType());
  RecordingListener every_door(CommandType());
  runtime::TopicSpec own_spec = Spec("per_door", ControlQos(), "test/front_left");
  own_spec.door = "front_left";
  auto own_reader = sub->CreateReader(own_spec, own_door);
  auto every_reader = sub->CreateReader(Spec("per_door", ControlQos(), "test/all"), every_door);
  auto writer = pub->CreateWriter(Spec("per_door", ControlQos(), "test/pub"));
  ASSERT_TRUE(own_reader && every_reader && writer);
  msg::ActuatorCommand command;
  command.header().door("front_right");
  {
    PeriodicWriter writing(**writer, &command, 10ms);  // until discovery has matched both
    ASSERT_TRUE(own_door.WaitFor(10s, [](auto& l) { return l.samples >= 1; }));
    ASSERT_TRUE(every_door.WaitFor(10s, [](auto& l) { return l.samples >= 1; }));
  }
  // front_right falls silent; both readers hold its instance, on one clock, with one deadline.
  const std::uint32_t every_before = every_door.Locked([](auto& l) { return l.deadline_total; });
  ASSERT_TRUE(
      every_door.WaitFor(10s, [&](auto& l) { return l.deadline_total >= every_before + 3; }));
  EXPECT_GT(own_door.Locked([](auto& l) { return l.samples; }), 0);  // the component judges it
  EXPECT_EQ(own_door.Locked([](auto& l) { return l.deadline_total; }), 0u);

  command.header().door("front_left");
  ASSERT_TRUE((*writer)->Write(&command));
  EXPECT_TRUE(own_door.WaitFor(10s, [](auto& l) { return l.deadline_total >= 1; }));
}

// A deleted writer unmatches at once: alive drops to 0 within milliseconds. DDS does not count
// that as lost liveliness (`lost` stays false); a reader treats "no alive writer" as input loss.
TEST(FastDdsTransport, DestroyedWriterIsReportedNoLongerAlive) {
  auto pub = MakeTransport(63, "pub");
  auto sub = MakeTransport(63, "sub");
  RecordingListener listener(CommandType());
  auto reader = sub->CreateReader(Spec("liveliness", ControlQos(), "test/sub"), listener);
  auto writer = pub->CreateWriter(Spec("liveliness", ControlQos(), "test/pub"));
  ASSERT_TRUE(reader && writer);
  Sample sample(CommandType(), 1);
  {
    PeriodicWriter writing(**writer, sample.get(), 10ms);
    ASSERT_TRUE(listener.WaitFor(10s, [](auto& l) { return l.samples > 0 && l.alive == 1; }));
  }
  writer->reset();
  EXPECT_TRUE(listener.WaitFor(1s, [](auto& l) { return l.alive == 0; }));
}

TEST(FastDdsTransport, LivelinessLostReportedWhenWriterProcessIsKilled) {
  // The child first: fork before this process starts Fast DDS threads.
  ChildProcess child({"/proc/self/exe", "--role=writer", "64", "killed"});
  ASSERT_TRUE(child.started());
  auto sub = MakeTransport(64, "sub");
  RecordingListener listener(CommandType());
  constexpr auto kLease = 200ms;
  auto reader = sub->CreateReader(Spec("killed", ControlQos(kLease), "test/sub"), listener);
  ASSERT_TRUE(reader);
  ASSERT_TRUE(listener.WaitFor(15s, [](auto& l) { return l.samples > 0 && l.alive == 1; }));

  child.Signal(SIGKILL);
  child.Wait();
  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(
      listener.WaitFor(10 * kLease, [](auto& l) { return l.liveliness_lost && l.alive == 0; }));
  const auto detected = std::chrono::duration_cast<std::chrono::milliseconds>(
      listener.Locked([](auto& l) { return l.liveliness_at; }) - killed_at);
  RecordProperty("liveliness_detection_ms", static_cast<int>(detected.count()));
  std::printf("liveliness loss of a SIGKILLed writer detected after %lld ms (lease %lld ms)\n",
              static_cast<long long>(detected.count()), static_cast<long long>(kLease.count()));
  EXPECT_LE(detected, 5 * kLease);
}

// A hung component: its process and participant live on, but its writer writes no more. The
// reader sees the writer lost one lease after the last sample (liveliness is asserted by
// writing, see fastdds_transport.h), and alive again with the next sample. Domain 171.
TEST(FastDdsTransport, WriterThatStopsWritingIsReportedLostAndRevivedByItsNextSample) {
  auto pub = MakeTransport(171, "pub");
  auto sub = MakeTransport(171, "sub");
  RecordingListener listener(CommandType());
  constexpr auto kLease = 200ms;
  auto reader = sub->CreateReader(Spec("hung", ControlQos(kLease), "test/sub"), listener);
  auto writer = pub->CreateWriter(Spec("hung", ControlQos(kLease), "test/pub"));
  ASSERT_TRUE(reader && writer);
  Sample sample(CommandType(), 1);
  {
    PeriodicWriter writing(**writer, sample.get(), 10ms);
    ASSERT_TRUE(listener.WaitFor(10s, [](auto& l) { return l.samples > 0 && l.alive == 1; }));
  }
  // The writer still exists; only its writes stopped. 10 leases: a bound a loaded machine keeps.
  EXPECT_TRUE(
      listener.WaitFor(10 * kLease, [](auto& l) { return l.liveliness_lost && l.alive == 0; }));
  PeriodicWriter writing_again(**writer, sample.get(), 10ms);
  EXPECT_TRUE(listener.WaitFor(10 * kLease, [](auto& l) { return l.alive == 1; }));
}

TEST(FastDdsTransport, IncompatibleQosDoesNotDeliver) {
  auto pub = MakeTransport(65, "pub");
  auto sub = MakeTransport(65, "sub");
  RecordingListener listener(CommandType());
  const auto reliable = Profile(Reliability::kReliable, Durability::kVolatile, 1, 0ms, 0ms);
  const auto best_effort = Profile(Reliability::kBestEffort, Durability::kVolatile, 1, 0ms, 0ms);
  auto reader = sub->CreateReader(Spec("mismatch", reliable, "test/sub"), listener);
  auto writer = pub->CreateWriter(Spec("mismatch", best_effort, "test/pub"));
  ASSERT_TRUE(reader && writer);
  // A compatible reader on the same topic proves the writer is discovered and writing.
  RecordingListener control(CommandType());
  auto control_reader = sub->CreateReader(Spec("mismatch", best_effort, "test/ok"), control);
  ASSERT_TRUE(control_reader);
  Sample sample(CommandType(), 1);
  PeriodicWriter writing(**writer, sample.get(), 10ms);
  ASSERT_TRUE(control.WaitFor(10s, [](auto& l) { return l.samples >= 20; }));
  EXPECT_EQ(listener.Locked([](auto& l) { return l.samples; }), 0);
}

TEST(FastDdsTransport, NoCallbackRunsAfterReaderIsDestroyed) {
  auto pub = MakeTransport(66, "pub");
  auto sub = MakeTransport(66, "sub");
  const auto qos = Profile(Reliability::kReliable, Durability::kVolatile, 16, 0ms, 0ms);
  auto writer = pub->CreateWriter(Spec("teardown", qos, "test/pub"));
  ASSERT_TRUE(writer);
  Sample sample(CommandType(), 1);
  PeriodicWriter writing(**writer, sample.get(), 1ms);

  struct SlowListener final : runtime::ReaderListener {
    std::atomic<bool> destroyed{false};
    std::atomic<int> samples{0}, late{0};
    void OnSample(const void*) override {
      if (destroyed) ++late;
      std::this_thread::sleep_for(2ms);  // widen the window a racing destructor would hit
      if (destroyed) ++late;
      ++samples;
    }
    void OnDeadlineMissed(std::uint32_t) override {}
    void OnLivelinessChanged(int, bool) override {}
  };
  for (int round = 0; round < 5; ++round) {
    SlowListener listener;
    auto reader = sub->CreateReader(Spec("teardown", qos, "test/sub"), listener);
    ASSERT_TRUE(reader);
    const auto end = std::chrono::steady_clock::now() + 10s;
    while (listener.samples < 10 && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_GE(listener.samples, 10);
    reader->reset();
    listener.destroyed = true;
    std::this_thread::sleep_for(20ms);
    EXPECT_EQ(listener.late, 0) << "round " << round;
  }
}

// What a killed process leaves in /dev/shm is removed; what a live one holds is not. A
// directory of the test's own stands for /dev/shm; a lock file is "held" by an flock on an
// open file description of this process, which conflicts with the one the function takes.
TEST(ZombieSegments, RemovesSegmentsWhoseLockIsFreeAndOldAndNothingElse) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("activedoor_zombie_segments_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto make = [&](const std::string& name, bool old) {
    std::ofstream(dir / name).put('x');
    if (old) {
      const utimbuf an_hour_ago{std::time(nullptr) - 3600, std::time(nullptr) - 3600};
      ::utime((dir / name).c_str(), &an_hour_ago);
    }
  };
  make("fastrtps_0123456789abcdef", true);  // dead owner: lock free, old
  make("fastrtps_0123456789abcdef_el", true);
  make("fastrtps_fedcba9876543210", true);  // live owner: lock held
  make("fastrtps_fedcba9876543210_el", true);
  make("fastrtps_00000000000000aa", false);  // just created, not locked yet
  make("fastrtps_00000000000000aa_el", false);
  make("fastrtps_port7411", true);  // ports are Fast DDS's own business
  make("fastrtps_port7411_el", true);
  make("other_segment", true);
  const int held = ::open((dir / "fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);

  EXPECT_EQ(runtime::fastdds::RemoveZombieSegments(dir.string(), std::chrono::seconds(10)), 1);
  ::close(held);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_0123456789abcdef"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_0123456789abcdef_el"));
  for (const char* kept : {"fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el",
                           "fastrtps_00000000000000aa", "fastrtps_00000000000000aa_el",
                           "fastrtps_port7411", "fastrtps_port7411_el", "other_segment"}) {
    EXPECT_TRUE(fs::exists(dir / kept)) << kept;
  }
  fs::remove_all(dir);
}

TEST(EndpointUserData, RoundTripsOwnerAndDepthAndToleratesForeignText) {
  const std::string text = runtime::EncodeEndpointUserData({"front_left/hal", 16});
  EXPECT_EQ(text, "owner=front_left/hal;depth=16");
  const runtime::EndpointUserData back = runtime::DecodeEndpointUserData(text);
  EXPECT_EQ(back.owner, "front_left/hal");
  EXPECT_EQ(back.depth, 16);
  EXPECT_EQ(runtime::DecodeEndpointUserData("some other tool").owner, "some other tool");
  EXPECT_EQ(runtime::DecodeEndpointUserData("some other tool").depth, 0);
}

// --- activedoor topic against a transport of this process ------------------------------

TEST(TopicCommand, ListShowsAPublishedTopicWithTypeAndCounts) {
  auto pub = MakeTransport(67, "pub");
  auto writer = pub->CreateWriter(Spec("listed_topic", ControlQos(), "front_left/test"));
  ASSERT_TRUE(writer);
  const CommandResult r = Topic({"list", "--domain", "67"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("listed_topic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::string(kCommandType)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 writer, 0 readers"), std::string::npos) << r.out;
}

TEST(TopicCommand, EchoPrintsTheFieldsOfAStateSampleWrittenBeforeItStarted) {
  auto pub = MakeTransport(68, "pub");
  const auto state = Profile(Reliability::kReliable, Durability::kTransientLocal, 1, 0ms, 0ms);
  auto writer = pub->CreateWriter(Spec("echoed", state, "front_left/test"));
  ASSERT_TRUE(writer);
  Sample sample(CommandType(), 42);
  ASSERT_TRUE((*writer)->Write(sample.get()).ok());  // once, before echo exists: late joiner

  const CommandResult r = Topic({"echo", "echoed", "--domain", "68", "--count", "1"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, sample.Printed() + "---\n");  // every field, as the type prints it
  for (const char* field : {"header:", "door:", "sequence_number:", "torque:"}) {
    EXPECT_NE(r.out.find(field), std::string::npos) << "missing '" << field << "' in\n" << r.out;
  }
}

TEST(TopicCommand, EchoOfAnUnknownTopicFailsNamingIt) {
  const CommandResult r = Topic({"echo", "no_such_topic", "--domain", "68", "--wait", "0.5"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no_such_topic"), std::string::npos) << r.err;
}

TEST(TopicCommand, InfoReportsReliabilityMismatchOfBestEffortWriterAndReliableReader) {
  auto pub = MakeTransport(69, "ecu_pub");
  auto sub = MakeTransport(69, "ecu_sub");
  const auto reliable = Profile(Reliability::kReliable, Durability::kVolatile, 1, 0ms, 0ms);
  const auto best_effort = Profile(Reliability::kBestEffort, Durability::kVolatile, 1, 0ms, 0ms);
  RecordingListener listener(CommandType());
  auto writer = pub->CreateWriter(Spec("info_topic", best_effort, "front_left/writer_comp"));
  auto reader = sub->CreateReader(Spec("info_topic", reliable, "front_left/reader_comp"), listener);
  ASSERT_TRUE(writer && reader);

  const CommandResult r = Topic({"info", "info_topic", "--domain", "69"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* expected :
       {"writers: 1", "readers: 1", "front_left/writer_comp", "front_left/reader_comp",
        "participant: ecu_pub", "best_effort, volatile, keep_last 1", "INCOMPATIBLE",
        "reliability: reader requests reliable, writer offers best_effort"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << "missing '" << expected << "' in\n"
                                                       << r.out;
  }
}

TEST(TopicCommand, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Topic({}).code, 2);
  EXPECT_EQ(Topic({"frobnicate"}).code, 2);
  EXPECT_EQ(Topic({"echo"}).code, 2);
  EXPECT_EQ(Topic({"echo", "x", "--count", "0"}).code, 2);
  EXPECT_EQ(Topic({"list", "--domain", "abc"}).code, 2);
  const CommandResult r = Topic({"hz", "x", "--bogus", "1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
}

QosProfile CommandQos() {
  return Profile(Reliability::kReliable, Durability::kVolatile, 16, 0ms, 0ms);
}

int MatchedReaders(const runtime::Transport& transport, const std::string& topic) {
  for (const runtime::EndpointMatch& e : transport.Endpoints()) {
    if (e.is_reader && e.topic == topic) return e.matched;
  }
  return -1;
}

// Without a liveliness lease only the participant lease tells that a writer's process is gone:
// its writers are unmatched after FastDdsOptions::participant_lease (3 s), not after Fast DDS's
// default 20 s. Domain 172.
TEST(FastDdsTransport, KilledWriterOfATopicWithoutLeaseIsUnmatchedWithinTheParticipantLease) {
  ChildProcess child({"/proc/self/exe", "--role=command-writer", "172", "no_lease"});
  ASSERT_TRUE(child.started());
  auto sub = MakeTransport(172, "sub");
  RecordingListener listener(CommandType());
  auto reader = sub->CreateReader(Spec("no_lease", CommandQos(), "test/sub"), listener);
  ASSERT_TRUE(reader);
  ASSERT_TRUE(listener.WaitFor(15s, [](auto& l) { return l.samples > 0; }));
  ASSERT_EQ(MatchedReaders(*sub, "no_lease"), 1);

  child.Signal(SIGKILL);
  child.Wait();
  // The lease runs from the last announcement heard, so the writer is dropped at most 3 s after
  // the kill; 10 s is a generous bound and still half of Fast DDS's default 20 s.
  const auto killed_at = std::chrono::steady_clock::now();
  const auto end = killed_at + 10s;
  while (MatchedReaders(*sub, "no_lease") != 0 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(50ms);
  }
  std::printf("writer of a SIGKILLed process unmatched after %lld ms\n",
              static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                         std::chrono::steady_clock::now() - killed_at)
                                         .count()));
  EXPECT_EQ(MatchedReaders(*sub, "no_lease"), 0);
}

// Two ECUs on one host over shared memory; one is SIGKILLed mid-stream in both directions (it
// writes to the survivor and reads what the survivor writes). The survivor must notice the loss,
// hear a peer started afterwards, and delete its participant right after killing that second
// peer, without a hang or a crash. All of that runs in a child (--role=shm-survivor) whose exit
// code names the step that failed; this test only judges the exit. Domain 173.
TEST(FastDdsTransport, SurvivorOfASigkilledSharedMemoryPeerNoticesTheLossAndShutsDownCleanly) {
  ChildProcess survivor({"/proc/self/exe", "--role=shm-survivor", "173", "shm_killed"});
  ASSERT_TRUE(survivor.started());
  // Discovery of two peers, two leases and the teardown take seconds; 90 s only tells a hang.
  const std::optional<int> status = survivor.WaitFor(90s);
  ASSERT_TRUE(status.has_value()) << "the survivor hung (killed after 90 s)";
  ASSERT_FALSE(WIFSIGNALED(*status)) << "the survivor died from signal " << WTERMSIG(*status);
  ASSERT_TRUE(WIFEXITED(*status));
  EXPECT_EQ(WEXITSTATUS(*status), 0) << "see RunSharedMemorySurvivor for what the code means";
}

// The child of LivelinessLostReportedWhenWriterProcessIsKilled and of
// KilledWriterOfATopicWithoutLeaseIsUnmatchedWithinTheParticipantLease: writes until killed.
int RunWriter(int domain, const std::string& topic, const QosProfile& qos) {
  auto transport = MakeTransport(domain, "killed_writer");
  auto writer = transport->CreateWriter(Spec(topic, qos, "test/child"));
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.message().c_str());
    return 1;
  }
  Sample sample(CommandType(), 1);
  for (;;) {
    (void)(*writer)->Write(sample.get());
    std::this_thread::sleep_for(10ms);
  }
}

// The peer of the shared-memory SIGKILL test: writes `topic` (control QoS) at 1 kHz, the rate
// of a control loop, and reads `topic`_back until killed.
int RunSharedMemoryPeer(int domain, const std::string& topic) {
  auto transport = MakeTransport(domain, "shm_peer", true);
  RecordingListener listener(CommandType());
  auto reader = transport->CreateReader(Spec(topic + "_back", ControlQos(), "test/peer"), listener);
  auto writer = transport->CreateWriter(Spec(topic, ControlQos(), "test/peer"));
  if (!reader || !writer) return 1;
  Sample sample(CommandType(), 1);
  for (;;) {
    (void)(*writer)->Write(sample.get());
    std::this_thread::sleep_for(1ms);
  }
}

// The survivor of the shared-memory SIGKILL test. Exit codes: 0 all well; 2 no child process;
// 3 no reader or writer; 10 + 10 * round: no sample from that round's peer; 11 + 10 * round:
// its loss not noticed. The teardown at the end must simply return (a hang or a crash is judged
// by the parent).
int RunSharedMemorySurvivor(int domain, const std::string& topic) {
  constexpr int kRounds = 4;  // the last peer is killed just before this process shuts down
  // The first peer is forked before this process starts Fast DDS threads; later ones exec at
  // once after fork (see child_process.h), which is safe in a process with threads.
  auto peer = std::make_unique<ChildProcess>(
      std::vector<std::string>{"/proc/self/exe", "--role=shm-peer", std::to_string(domain), topic});
  auto transport = MakeTransport(domain, "shm_survivor", true);
  RecordingListener listener(CommandType());
  constexpr auto kLease = 200ms;
  auto reader = transport->CreateReader(Spec(topic, ControlQos(kLease), "test/survivor"), listener);
  auto writer = transport->CreateWriter(Spec(topic + "_back", ControlQos(), "test/survivor"));
  if (!reader || !writer) return 3;
  Sample sample(CommandType(), 2);
  auto writing = std::make_unique<PeriodicWriter>(**writer, sample.get(), 1ms);
  for (int round = 0; round < kRounds; ++round) {
    if (round > 0) {
      peer = std::make_unique<ChildProcess>(std::vector<std::string>{
          "/proc/self/exe", "--role=shm-peer", std::to_string(domain), topic});
    }
    if (!peer->started()) return 2;
    // Still working after the earlier kills: the new peer is heard over the same transport.
    const int heard_before = listener.Locked([](auto& l) { return l.samples; });
    if (!listener.WaitFor(15s, [&](auto& l) { return l.samples > heard_before && l.alive == 1; })) {
      return 10 + 10 * round;
    }
    std::this_thread::sleep_for(100ms);  // both directions streaming
    peer->Signal(SIGKILL);
    peer->Wait();
    if (round == kRounds - 1) break;
    // Ten leases: a bound a loaded host keeps (the lease itself is 200 ms).
    if (!listener.WaitFor(10 * kLease, [](auto& l) { return l.liveliness_lost && l.alive == 0; })) {
      return 11 + 10 * round;
    }
    listener.Locked([](auto& l) { l.liveliness_lost = false; });
  }
  // The last peer was killed while both directions streamed, and the participant goes at once:
  // the case that hung or crashed Fast DDS 2.9's shared-memory transport (delete_input_channel).
  writing.reset();
  reader->reset();
  writer->reset();
  transport.reset();
  return 0;
}

}  // namespace
}  // namespace activedoor::testing

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--role=writer") == 0) {
    return activedoor::testing::RunWriter(std::atoi(argv[2]), argv[3],
                                          activedoor::testing::ControlQos());
  }
  if (argc == 4 && std::strcmp(argv[1], "--role=command-writer") == 0) {
    return activedoor::testing::RunWriter(std::atoi(argv[2]), argv[3],
                                          activedoor::testing::CommandQos());
  }
  if (argc == 4 && std::strcmp(argv[1], "--role=shm-peer") == 0) {
    return activedoor::testing::RunSharedMemoryPeer(std::atoi(argv[2]), argv[3]);
  }
  if (argc == 4 && std::strcmp(argv[1], "--role=shm-survivor") == 0) {
    return activedoor::testing::RunSharedMemorySurvivor(std::atoi(argv[2]), argv[3]);
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
