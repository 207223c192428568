// `activedoor topic` against real participants: writers in child processes, raw Fast DDS
// endpoints in partitions, a Fast DDS discovery server. Domains 150-169, one per test.
//
// The binary doubles as the processes the tests start:
//   topic_command_test --role=writer <domain> <topic>
//   topic_command_test --role=history-writer <domain> <topic> <history> <period_ms> <ready_file>
//   topic_command_test --role=topic <output_prefix> <topic subcommand words...>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/fastdds_type_support.h"
#include "activedoor/msg/introspection.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "child_process.h"
#include "topic_command_runner.h"
#include "topic_subcommands.h"

namespace activedoor::testing {
namespace {

namespace dds = eprosima::fastdds::dds;
using namespace std::chrono_literals;
using runtime::Durability;
using runtime::QosProfile;
using runtime::Reliability;

constexpr const char* kCommandType = "activedoor::msg::ActuatorCommand";

const runtime::TopicType& CommandType() { return runtime::TopicTypeOf<msg::ActuatorCommand>(); }

std::unique_ptr<runtime::Transport> MakeTransport(int domain, const std::string& name) {
  auto t = runtime::CreateFastDdsTransport({domain, name});
  if (!t) throw std::runtime_error(t.message());
  return std::move(*t);
}

runtime::TopicSpec Spec(const std::string& topic, QosProfile qos, const std::string& owner) {
  return {topic, &CommandType(), std::move(qos), owner, {}};
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string SelfPath() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

// A child process of this binary in `role`, with `env` ("NAME=value") added to its
// environment (through env(1): between fork and exec nothing may allocate).
std::vector<std::string> Role(const std::vector<std::string>& env, const std::string& role,
                              const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/env"};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.push_back(SelfPath());
  argv.push_back("--role=" + role);
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// A scratch directory of this test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("topic_command_test_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `activedoor topic <args>` in a child process with `env`, so that the child's Fast DDS
// reads that environment when it loads its profiles (once per process).
CommandResult TopicInChild(const ScratchDir& dir, const std::vector<std::string>& env,
                           const std::vector<std::string>& args) {
  const std::string prefix = dir / "topic";
  std::vector<std::string> role_args{prefix};
  role_args.insert(role_args.end(), args.begin(), args.end());
  ChildProcess child(Role(env, "topic", role_args));
  if (!child.started()) return {-1, "", "fork failed"};
  const int status = child.Wait();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(prefix + ".out"),
          ReadFile(prefix + ".err")};
}

// Interrupts a running echo or hz like Ctrl-C once `limit` has passed, so that a regression
// fails the test instead of hanging it.
class Watchdog {
 public:
  explicit Watchdog(std::chrono::seconds limit)
      : thread_([this, limit] {
          std::unique_lock lock(mutex_);
          if (!cv_.wait_for(lock, limit, [this] { return done_; })) {
            tools::topic_interrupted = true;
          }
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

bool WaitForFile(const std::string& path, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!std::filesystem::exists(path)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

// --- topic hz --------------------------------------------------------------------------------

// The last "average rate: X Hz" that hz printed; -1 if none.
double ReportedRate(const std::string& out) {
  double rate = -1;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    double value = 0;
    if (std::sscanf(line.c_str(), "average rate: %lf Hz", &value) == 1) rate = value;
  }
  return rate;
}

TEST(TopicHz, HistoryOfATransientLocalWriterIsNotCountedAsLiveSamples) {
  // The writer replays 20 samples written back to back (microseconds apart) to every late
  // transient-local reader, then writes one sample every 100 ms. hz must time the live
  // samples only. The writer sleeps at least 100 ms between two writes, so the true rate is
  // at most 10 Hz, whatever the machine's load (a load only makes it slower). The source
  // timestamp is taken inside write(), so a preempted write may shift one stamp by up to
  // the preemption; over 5 intervals (500 ms) twice the true rate leaves 250 ms for that.
  // A single interval of the replayed history (microseconds) in the window would put the
  // average beyond 1000 Hz.
  constexpr double kTrueRateHz = 10;
  ScratchDir dir;
  const std::string ready = dir / "history_written";
  ChildProcess writer(Role({}, "history-writer", {"150", "hz_history", "20", "100", ready}));
  ASSERT_TRUE(writer.started());
  ASSERT_TRUE(WaitForFile(ready, 30s)) << "the writer did not write its history";

  Watchdog watchdog(60s);
  const CommandResult r =
      Topic({"hz", "hz_history", "--domain", "150", "--count", "6", "--wait", "30"});
  ASSERT_EQ(r.code, 0) << r.err;
  const double rate = ReportedRate(r.out);
  RecordProperty("reported_rate_hz", std::to_string(rate));
  std::printf("hz reported %.3f Hz for a writer of at most %.0f Hz with 20 samples of history\n",
              rate, kTrueRateHz);
  EXPECT_GT(rate, 0) << r.out;
  EXPECT_LE(rate, 2 * kTrueRateHz) << r.out;
}

// --- topic list --------------------------------------------------------------------------------

TEST(TopicList, SaysTheListMayBePartialWhenDiscoveryCannotSettleWithinTheWait) {
  // One announcement period (3 s) must pass before discovery can settle, so within 0.3 s it
  // cannot, whatever was discovered by then.
  ChildProcess writer(Role({}, "writer", {"151", "partial_topic"}));
  ASSERT_TRUE(writer.started());
  const CommandResult r = Topic({"list", "--domain", "151", "--wait", "0.3"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "may be partial")) << r.err;
}

TEST(TopicList, WaitsUntilDiscoverySettlesAndListsAWriterOfAnotherProcess) {
  ChildProcess writer(Role({}, "writer", {"152", "settled_topic"}));
  ASSERT_TRUE(writer.started());
  // A generous maximum: on a loaded machine discovery settles later, never wrongly.
  const CommandResult r = Topic({"list", "--domain", "152", "--wait", "30"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "settled_topic")) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, "1 writer, 0 readers")) << r.out;
  EXPECT_FALSE(Contains(r.err, "partial")) << r.err;
}

// --- topic info / echo and partitions ----------------------------------------------------------

// A Fast DDS participant of its own with endpoints in given partitions; the runtime has no
// partitions, foreign systems may.
class RawParticipant {
 public:
  RawParticipant(int domain, const std::string& name) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(name);
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    participant_ = factory->create_participant(domain, qos);
    if (participant_ == nullptr) throw std::runtime_error("cannot create participant");
    dds::TypeSupport(msg::CreateFastDdsTopicDataType(kCommandType)).register_type(participant_);
  }
  ~RawParticipant() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

  dds::DataWriter* Writer(const std::string& topic, const std::vector<std::string>& partitions,
                          const std::string& owner) {
    dds::PublisherQos pub_qos;
    for (const auto& p : partitions) pub_qos.partition().push_back(p.c_str());
    dds::Publisher* publisher = participant_->create_publisher(pub_qos);
    dds::DataWriterQos qos = publisher->get_default_datawriter_qos();
    qos.user_data().data_vec(UserData(owner));
    return publisher->create_datawriter(Topic(topic), qos);
  }
  dds::DataReader* Reader(const std::string& topic, const std::vector<std::string>& partitions,
                          const std::string& owner, dds::DataReaderListener* listener) {
    dds::SubscriberQos sub_qos;
    for (const auto& p : partitions) sub_qos.partition().push_back(p.c_str());
    dds::Subscriber* subscriber = participant_->create_subscriber(sub_qos);
    dds::DataReaderQos qos = subscriber->get_default_datareader_qos();
    qos.user_data().data_vec(UserData(owner));
    return subscriber->create_datareader(Topic(topic), qos, listener);
  }

 private:
  dds::Topic* Topic(const std::string& name) {
    dds::Topic*& topic = topics_[name];
    if (topic == nullptr) {
      topic = participant_->create_topic(name, kCommandType, dds::TOPIC_QOS_DEFAULT);
    }
    return topic;
  }
  static std::vector<eprosima::fastrtps::rtps::octet> UserData(const std::string& owner) {
    const std::string text = runtime::EncodeEndpointUserData({owner, 1});
    return {text.begin(), text.end()};
  }
  dds::DomainParticipant* participant_;
  std::map<std::string, dds::Topic*> topics_;
};

struct CountingListener final : dds::DataReaderListener {
  std::atomic<int> samples{0};
  void on_data_available(dds::DataReader* reader) override {
    msg::ActuatorCommand sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) ++samples;
    }
  }
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
};

// Writes `sample` every `period` from a thread of its own until destroyed.
class RawPeriodicWriter {
 public:
  RawPeriodicWriter(dds::DataWriter* writer, std::chrono::milliseconds period)
      : thread_([this, writer, period] {
          msg::ActuatorCommand sample;
          sample.header().door("front_left");
          while (!stop_) {
            writer->write(&sample);
            std::this_thread::sleep_for(period);
          }
        }) {}
  ~RawPeriodicWriter() {
    stop_ = true;
    thread_.join();
  }
  RawPeriodicWriter(const RawPeriodicWriter&) = delete;
  RawPeriodicWriter& operator=(const RawPeriodicWriter&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(TopicInfo, PartitionMismatchIsReportedAsNotMatchingAndNamesThePartitions) {
  RawParticipant left(153, "left_ecu"), right(153, "right_ecu");
  dds::DataWriter* writer = left.Writer("partitioned", {"left_door"}, "left/writer");
  CountingListener apart, pattern;
  ASSERT_NE(right.Reader("partitioned", {"right_door"}, "right/apart", &apart), nullptr);
  ASSERT_NE(right.Reader("partitioned", {"*_door"}, "right/pattern", &pattern), nullptr);
  ASSERT_NE(writer, nullptr);

  // What Fast DDS itself does with the two pairs, which info must report alike.
  {
    RawPeriodicWriter writing(writer, 10ms);
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (pattern.samples < 20 && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(10ms);
    }
  }
  ASSERT_GE(pattern.samples, 20) << "the reader in a matching partition got no samples";
  EXPECT_EQ(apart.samples, 0);

  const CommandResult r = Topic({"info", "partitioned", "--domain", "153"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* expected :
       {"partition:   'left_door'", "partition:   'right_door'", "partition:   '*_door'",
        "(left/writer) -> reader 1 (right/apart): INCOMPATIBLE",
        "(left/writer) -> reader 2 (right/pattern): match",
        "partition: writer in 'left_door', reader in 'right_door', none in common"}) {
    EXPECT_TRUE(Contains(r.out, expected)) << "missing '" << expected << "' in\n" << r.out;
  }
}

TEST(TopicEcho, ReadsAWriterInANonDefaultPartition) {
  RawParticipant left(160, "left_ecu");
  dds::DataWriter* writer = left.Writer("partitioned_echo", {"left_door"}, "left/writer");
  ASSERT_NE(writer, nullptr);
  RawPeriodicWriter writing(writer, 20ms);
  Watchdog watchdog(60s);  // without the writer's partition, echo would wait forever
  const CommandResult r =
      Topic({"echo", "partitioned_echo", "--domain", "160", "--count", "1", "--wait", "20"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "door: \"front_left\"")) << r.out;
}

// --- topic pub --------------------------------------------------------------------------------

// Keeps every ActuatorCommand a runtime reader receives.
class CommandRecorder final : public runtime::ReaderListener {
 public:
  void OnSample(const void* sample) override {
    std::lock_guard lock(mutex_);
    received_.push_back(*static_cast<const msg::ActuatorCommand*>(sample));
  }
  void OnDeadlineMissed(std::uint32_t) override {}
  void OnLivelinessChanged(int, bool) override {}
  std::vector<msg::ActuatorCommand> Received() {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  std::mutex mutex_;
  std::vector<msg::ActuatorCommand> received_;
};

TEST(TopicPub, WritesTypedFieldsThatARuntimeReaderReceives) {
  // The "command" profile of QosTable::Defaults(): reliable, volatile, so only samples
  // written after the match arrive, and in order.
  auto sub = MakeTransport(154, "ecu_sub");
  CommandRecorder recorder;
  const QosProfile command{"command", Reliability::kReliable, Durability::kVolatile, 16, 0ms, 0ms};
  auto reader = sub->CreateReader(Spec("pub_command", command, "front_left/hal"), recorder);
  ASSERT_TRUE(reader) << reader.message();

  const CommandResult r = Topic(
      {"pub", "pub_command", "{door: front_left, mode: ACTUATOR_MODE_TORQUE, torque: [1.5, -2.25]}",
       "source=COMMAND_SOURCE_SAFETY", "torque_limit[0]=40", "--domain", "154", "--count", "3",
       "--rate", "20", "--wait", "20"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "published 3 samples on 'pub_command' to 1 reader")) << r.out;

  const auto received = recorder.Received();
  ASSERT_FALSE(received.empty());
  const msg::ActuatorCommand& last = received.back();
  EXPECT_EQ(last.header().door(), "front_left");
  EXPECT_EQ(last.header().sequence_number(), 3u);  // the tool numbers its samples
  EXPECT_GT(last.header().stamp_ns(), 0u);         // and stamps them on the steady clock
  EXPECT_EQ(last.mode(), msg::ACTUATOR_MODE_TORQUE);
  EXPECT_EQ(last.source(), msg::COMMAND_SOURCE_SAFETY);
  EXPECT_EQ(last.torque(), (std::vector<double>{1.5, -2.25}));
  EXPECT_EQ(last.torque_limit(), (std::vector<double>{40}));
  EXPECT_EQ(last.input_stamp_ns(), 0u);  // not given: the IDL default
  for (std::size_t i = 1; i < received.size(); ++i) {
    EXPECT_LT(received[i - 1].header().sequence_number(), received[i].header().sequence_number());
  }
}

TEST(TopicPub, BadFieldsOfADiscoveredTopicExitWithTwoNamingFieldValueAndWhy) {
  auto ecu = MakeTransport(155, "ecu");
  const QosProfile command{"command", Reliability::kReliable, Durability::kVolatile, 16, 0ms, 0ms};
  auto writer = ecu->CreateWriter(Spec("pub_checked", command, "front_left/motion_control"));
  ASSERT_TRUE(writer);
  const CommandResult r = Topic({"pub", "pub_checked", "torque[8]=1", "--domain", "155"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "activedoor topic pub: field 'torque[8]' = '1': index 8 is beyond the IDL bound 8 "
            "(0..7)\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(TopicPub, BadInputWithAGivenTypeExitsWithTwoBeforeAnyDiscovery) {
  struct Case {
    std::vector<std::string> args;
    std::string expected;
    long lines;  // a usage error adds the usage line
  };
  const std::vector<Case> cases = {
      {{"pub", "t", "mode=TORQUE", "--type", "ActuatorCommand"},
       "field 'mode' = 'TORQUE': not an enumerator of ActuatorControlMode",
       1},
      {{"pub", "t", "{door: front_left, mood: calm}", "--type", "ActuatorCommand"},
       "field 'mood' = 'calm': no field 'mood' in ActuatorCommand",
       1},
      {{"pub", "t", "torque_limit=[1,2,3,4,5,6,7,8,9]", "--type", kCommandType},
       "field 'torque_limit' = '[1, 2, 3, 4, 5, 6, 7, 8, 9]': length 9 is beyond the IDL bound 8",
       1},
      {{"pub", "t", "{}", "--type", "Nothing"}, "--type 'Nothing' is not a topic type", 1},
      {{"pub", "t", "{}", "--rate", "0"}, "--rate '0' is not 0 < Hz <= 10000", 2},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--domain", "156"});
    const CommandResult r = Topic(args);
    EXPECT_EQ(r.code, 2) << c.args[2];
    EXPECT_TRUE(Contains(r.err, c.expected)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), c.lines) << r.err;
  }
}

// --- a Fast DDS discovery server ----------------------------------------------------------------

// The participant profile an ECU gets to join a discovery server at 127.0.0.1:`port` (server
// id 0, the GUID prefix `fastdds discovery -i 0` takes).
std::string ClientProfile(int port) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="discovery_client" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>)" +
         std::to_string(port) + R"(</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
)";
}

constexpr const char* kDiscoveryServer = "/usr/bin/fast-discovery-server";

// `fastdds discovery -i <id>` on 127.0.0.1:<port>, its banner silenced (exec keeps the pid, so
// the ChildProcess kills the server itself).
std::vector<std::string> DiscoveryServer(int id, int port) {
  return {"/bin/sh", "-c",
          std::string("exec ") + kDiscoveryServer + " -i " + std::to_string(id) +
              " -l 127.0.0.1 -p " + std::to_string(port) + " >/dev/null 2>&1"};
}

// Without the server's help nothing is discovered: clients do not announce themselves on
// multicast, so the tool sees the writer only if it uses the server too. And a plain client
// learns only of endpoints matching its own (none, for `list`), so the tool has to join as a
// SUPER_CLIENT.
void ExpectToolsSeeTheWriterThroughTheServer(const ScratchDir& dir,
                                             const std::vector<std::string>& env, int domain,
                                             const std::string& topic) {
  ChildProcess writer(Role(env, "writer", {std::to_string(domain), topic}));
  ASSERT_TRUE(writer.started());
  const std::string d = std::to_string(domain);
  const CommandResult list = TopicInChild(dir, env, {"list", "--domain", d, "--wait", "30"});
  EXPECT_EQ(list.code, 0) << list.err;
  EXPECT_TRUE(Contains(list.out, topic)) << list.out << list.err;
  const CommandResult echo =
      TopicInChild(dir, env, {"echo", topic, "--domain", d, "--count", "1", "--wait", "30"});
  EXPECT_EQ(echo.code, 0) << echo.err;
  EXPECT_TRUE(Contains(echo.out, "door: ")) << echo.out << echo.err;
}

TEST(TopicDiscoveryServer, AnXmlProfileOfTheEcusReachesTheToolsParticipant) {
  if (access(kDiscoveryServer, X_OK) != 0) GTEST_SKIP() << kDiscoveryServer << " not installed";
  constexpr int kPort = 20157;
  ChildProcess server(DiscoveryServer(0, kPort));
  ASSERT_TRUE(server.started());
  ScratchDir dir;
  const std::string profile = dir / "client.xml";
  std::ofstream(profile) << ClientProfile(kPort);
  ExpectToolsSeeTheWriterThroughTheServer(dir, {"FASTRTPS_DEFAULT_PROFILES_FILE=" + profile}, 157,
                                          "ds_xml_topic");
}

TEST(TopicDiscoveryServer, RosDiscoveryServerOfTheEcusReachesTheToolsParticipant) {
  if (access(kDiscoveryServer, X_OK) != 0) GTEST_SKIP() << kDiscoveryServer << " not installed";
  // Server id 1 (the second entry of ROS_DISCOVERY_SERVER), so it differs from the other
  // test's server in GUID as well as in port.
  constexpr int kPort = 20158;
  ChildProcess server(DiscoveryServer(1, kPort));
  ASSERT_TRUE(server.started());
  ScratchDir dir;
  ExpectToolsSeeTheWriterThroughTheServer(
      dir, {"ROS_DISCOVERY_SERVER=;127.0.0.1:" + std::to_string(kPort)}, 158, "ds_env_topic");
}

// --- the roles of child processes ----------------------------------------------------------------

// Writes a command sample every 50 ms until killed.
int RunWriter(int domain, const std::string& topic) {
  auto transport = MakeTransport(domain, "test_writer");
  const QosProfile qos{"state", Reliability::kReliable, Durability::kTransientLocal, 1, 0ms, 0ms};
  auto writer = transport->CreateWriter(Spec(topic, qos, "test/writer"));
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.message().c_str());
    return 1;
  }
  msg::ActuatorCommand sample;
  sample.header().door("front_left");
  for (;;) {
    (void)(*writer)->Write(&sample);
    std::this_thread::sleep_for(50ms);
  }
}

// Writes `history` samples back to back into a transient-local history of that depth,
// creates `ready_file`, then writes one sample every `period_ms` until killed.
int RunHistoryWriter(int domain, const std::string& topic, int history, int period_ms,
                     const std::string& ready_file) {
  auto transport = MakeTransport(domain, "history_writer");
  const QosProfile qos{
      "diagnostics", Reliability::kReliable, Durability::kTransientLocal, history, 0ms, 0ms};
  auto writer = transport->CreateWriter(Spec(topic, qos, "test/history_writer"));
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.message().c_str());
    return 1;
  }
  msg::ActuatorCommand sample;
  sample.header().door("front_left");
  std::uint32_t sequence = 0;
  for (int i = 0; i < history; ++i) {
    sample.header().sequence_number(++sequence);
    (void)(*writer)->Write(&sample);
  }
  std::ofstream(ready_file) << "written\n";
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
    sample.header().sequence_number(++sequence);
    (void)(*writer)->Write(&sample);
  }
}

int RunTopic(const std::string& prefix, std::vector<std::string> args) {
  std::ofstream out(prefix + ".out"), err(prefix + ".err");
  return tools::TopicCommand(args, out, err);
}

}  // namespace
}  // namespace activedoor::testing

int main(int argc, char** argv) {
  using namespace activedoor::testing;
  const std::string role = argc > 1 ? argv[1] : "";
  if (role == "--role=writer" && argc == 4) return RunWriter(std::atoi(argv[2]), argv[3]);
  if (role == "--role=history-writer" && argc == 7) {
    return RunHistoryWriter(std::atoi(argv[2]), argv[3], std::atoi(argv[4]), std::atoi(argv[5]),
                            argv[6]);
  }
  if (role == "--role=topic" && argc >= 3) {
    return RunTopic(argv[2], std::vector<std::string>(argv + 3, argv + argc));
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
