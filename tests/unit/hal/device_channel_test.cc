// One row of the hal's channel table on its own: DoorSensor_Fast frames from the real database
// into a ChannelTable, faults and log lines into a recording HealthSink. No bus, no component.
#include "activedoor/hal/device_channel.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/sensor_node.h"

namespace activedoor::hal {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class RecordingHealth final : public HealthSink {
 public:
  void Report(std::uint32_t code, const std::string& text) override {
    reports.push_back(text);
    faults[code] = text;
  }
  void Clear(std::uint32_t code) override { faults.erase(code); }
  runtime::Logger& log() override { return logger_; }
  RejectLog& rejects() override { return rejects_; }

  std::vector<std::string> reports;
  std::map<std::uint32_t, std::string> faults;  // active

 private:
  runtime::Logger logger_{"test"};
  RejectLog rejects_;
};

struct Row {
  can::Database db = std::move(*can::LoadDbc(ACTIVEDOOR_DEFAULT_DBC));
  devices::SensorNodeFastCodec sender = std::move(*devices::SensorNodeFastCodec::Create(db));
  ChannelTable table;
  RecordingHealth health;
  int decoded = 0;
  CodecChannel<devices::SensorNodeFastCodec, devices::SensorNodeFast>* channel = nullptr;

  explicit Row(bool required = true) {
    channel = table.Add<devices::SensorNodeFast>(
        devices::SensorNodeFastCodec::Create(db),
        {.fault_code = 1,
         .required = required,
         .effect = "; drives in safe state",
         .timeout_ns = 1'500'000},
        {.decoded = [this](const devices::SensorNodeFast&, std::int64_t) { ++decoded; }});
  }
  // One frame at `now` (the table routes it by id), then the cycle's Watch.
  void Step(std::int64_t now, const std::function<void(can::Frame&)>& alter = {}) {
    auto frame = sender.Encode({.angle_valid = true, .hinge_angle = 0.5});
    ASSERT_TRUE(frame) << frame.message();
    if (alter) alter(*frame);
    if (DeviceChannel* c = table.Find(*frame)) c->Receive(*frame, now, health);
    Watch(now);
  }
  void Watch(std::int64_t now) {
    for (auto& c : table) c->Watch(now, 0, health);
  }
};

TEST(DeviceChannel, TheTableRoutesAFrameByIdAndADecodedOneMakesTheChannelUsable) {
  Row row;
  ASSERT_TRUE(row.table.status()) << row.table.status().message();
  ASSERT_NE(row.channel, nullptr);
  for (int ms = 0; ms < 10; ++ms) row.Step(ms * kMs);
  // The first frames only bring the E2E window to VALID; from then on every frame decodes.
  const int decoded = row.decoded;
  EXPECT_GT(decoded, 0);
  for (int ms = 10; ms < 20; ++ms) row.Step(ms * kMs);
  EXPECT_EQ(row.decoded, decoded + 10);
  EXPECT_TRUE(row.channel->usable(19 * kMs));
  EXPECT_EQ(row.channel->value().hinge_angle, 0.5);
  EXPECT_TRUE(row.health.faults.empty());
  can::Frame other;
  other.id = 0x7FF;
  EXPECT_EQ(row.table.Find(other), nullptr) << "a frame of no row's id belongs to nobody";
}

TEST(DeviceChannel, WrongLengthIsOneReportPerRunOfTheCauseAndTheSignalsAreInvalid) {
  Row row;
  for (int ms = 0; ms < 10; ++ms) row.Step(ms * kMs);
  const std::size_t before = row.health.reports.size();
  const auto shorten = [](can::Frame& f) { f.size = 8; };
  row.Step(10 * kMs, shorten);
  row.Step(11 * kMs, shorten);
  EXPECT_FALSE(row.channel->usable(11 * kMs));
  ASSERT_GE(row.health.reports.size(), before + 1);
  int length_reports = 0;
  for (std::size_t i = before; i < row.health.reports.size(); ++i) {
    if (row.health.reports[i].rfind("DoorSensor_Fast (0x120): wrong length", 0) == 0) {
      ++length_reports;
    }
  }
  EXPECT_EQ(length_reports, 1) << "the second bad frame of the same cause is not reported again";
  // The E2E state it led to names the cause instead of the bare status.
  EXPECT_NE(row.health.faults[1].find("after wrong length"), std::string::npos)
      << row.health.faults[1];
  // Good frames again: the E2E window re-validates, the fault clears.
  for (int ms = 12; ms < 40; ++ms) row.Step(ms * kMs);
  EXPECT_TRUE(row.channel->usable(39 * kMs));
  EXPECT_TRUE(row.health.faults.empty());
}

TEST(DeviceChannel, SilentRequiredDeviceFaultsAfterTheStartupGraceAndAnOptionalOneNever) {
  Row required(true);
  Row optional(false);
  // The start-up grace is 100 ms (longer than min_ok_init timeouts of 1.5 ms).
  for (std::int64_t ms = 0; ms <= 100; ++ms) {
    required.Watch(ms * kMs);
    optional.Watch(ms * kMs);
  }
  EXPECT_TRUE(required.health.faults.empty()) << "within the grace";
  required.Watch(101 * kMs);
  optional.Watch(101 * kMs);
  ASSERT_EQ(required.health.faults.count(1), 1u);
  EXPECT_NE(required.health.faults[1].find("DoorSensor_Fast (0x120): no valid frame within 100 ms"),
            std::string::npos)
      << required.health.faults[1];
  EXPECT_NE(required.health.faults[1].find("; drives in safe state"), std::string::npos);
  EXPECT_TRUE(optional.health.faults.empty());
}

TEST(DeviceChannel, TimeoutBelowTheCycleTimeIsATableErrorNamingTheParameter) {
  const can::Database db = std::move(*can::LoadDbc(ACTIVEDOOR_DEFAULT_DBC));
  ChannelTable table;
  auto* c = table.Add<devices::SensorNodeFast>(
      devices::SensorNodeFastCodec::Create(db),
      {.fault_code = 1, .timeout_ns = 500'000, .timeout_parameter = "sensor_timeout"});
  EXPECT_EQ(c, nullptr);
  ASSERT_FALSE(table.status());
  EXPECT_NE(table.status().message().find("parameter sensor_timeout: 0.5 ms is below the 1 ms"),
            std::string::npos)
      << table.status().message();
}

}  // namespace
}  // namespace activedoor::hal
