// hal/door.dbc: the one database the hal and the simulated ECUs share.
#include <gtest/gtest.h>

#include <set>

#include "activedoor/can/codec.h"
#include "activedoor/can/e2e_protector.h"
#include "test_support.h"

namespace activedoor::can {
namespace {

using testing::DoorDatabase;
using testing::DoorMessage;

TEST(DoorDbcTest, LoadsWithoutWarnings) {
  const Database& db = DoorDatabase();
  EXPECT_EQ(db.messages().size(), 12u);
  EXPECT_TRUE(db.warnings().empty()) << db.warnings().front();
}

// The project's own database must stay clean: strict validation turns any warning (an unknown
// node, a range the bits cannot hold, a dangling comment, ...) into a load error.
TEST(DoorDbcTest, LoadsStrictlyWithZeroWarnings) {
  Expected<Database> db = LoadDbc(ACTIVEDOOR_DOOR_DBC, {.strict = true});
  ASSERT_TRUE(db) << db.message();
  EXPECT_EQ(db->messages().size(), 12u);
  EXPECT_TRUE(db->warnings().empty()) << db->warnings().front();
}

TEST(DoorDbcTest, DescribesEveryDeviceOfTheDoor) {
  std::set<std::string> nodes;
  for (const Node& node : DoorDatabase().nodes()) {
    nodes.insert(node.name);
    EXPECT_FALSE(node.comment.empty()) << node.name;
  }
  EXPECT_EQ(nodes, (std::set<std::string>{"DoorEcu", "Drive1", "Drive2", "SensorNode", "DoorLock",
                                          "RemoteControl", "Ultrasonic"}));
}

TEST(DoorDbcTest, BusIsCanFdAtOneAndFourMbit) {
  EXPECT_EQ(AttributeInt(DoorDatabase().FindAttribute("Baudrate")), 1'000'000);
  EXPECT_EQ(AttributeInt(DoorDatabase().FindAttribute("BaudrateCANFD")), 4'000'000);
}

TEST(DoorDbcTest, EveryFrameIsCyclicFdWithBitRateSwitch) {
  for (const Message& m : DoorDatabase().messages()) {
    EXPECT_TRUE(m.cycle_time_ms.has_value()) << m.name;
    EXPECT_TRUE(m.fd) << m.name;
    EXPECT_TRUE(m.bitrate_switch) << m.name;
    EXPECT_FALSE(m.extended) << m.name;
    EXPECT_FALSE(m.comment.empty()) << m.name;
  }
}

TEST(DoorDbcTest, ControlLoopFramesRunAtOneKilohertz) {
  for (const char* name : {"Drive1_Command", "Drive2_Command", "Drive1_Feedback", "Drive2_Feedback",
                           "DoorSensor_Fast"}) {
    EXPECT_EQ(DoorMessage(name).cycle_time_ms, 1) << name;
  }
}

TEST(DoorDbcTest, EveryFrameIsE2eProtectedWithItsOwnDataId) {
  std::set<std::uint16_t> ids;
  for (const Message& m : DoorDatabase().messages()) {
    Status layout = ValidateE2eLayout(m);
    EXPECT_TRUE(layout) << layout.message();
    if (m.e2e_data_id) {
      EXPECT_TRUE(ids.insert(*m.e2e_data_id).second) << m.name;
    }
  }
}

TEST(DoorDbcTest, EverySignalHasACommentAndEveryPhysicalOneAUnit) {
  for (const Message& m : DoorDatabase().messages()) {
    for (const Signal& s : m.signals) {
      EXPECT_FALSE(s.comment.empty()) << m.name << "." << s.name;
      const bool flag_or_count = s.length == 1 || s.name.find("Count") != std::string::npos ||
                                 !s.value_labels.empty() || s.name.ends_with("_Crc") ||
                                 s.name.ends_with("_Counter");
      if (!flag_or_count) {
        EXPECT_FALSE(s.unit.empty()) << m.name << "." << s.name;
      }
    }
  }
}

TEST(DoorDbcTest, DriveCommandIsMultiplexedByMode) {
  const Message& command = DoorMessage("Drive1_Command");
  ASSERT_TRUE(command.multiplexor.has_value());
  EXPECT_EQ(command.signals[*command.multiplexor].name, "Drive1Cmd_Mode");
  EXPECT_EQ(command.FindSignal("Drive1Cmd_ForceSetpoint")->mux_value, 2u);
}

TEST(DoorDbcTest, SensorResolutionMeetsTheThesisFigures) {
  const Message& fast = DoorMessage("DoorSensor_Fast");
  // Accelerometer resolution better than 0.001 g (thesis 5.2.2).
  EXPECT_LT(fast.FindSignal("DoorSensorFast_Accel")->factor, 0.001 * 9.80665);
  // Potentiometer quantisation well below its noise (sigma ~ 1.7e-4 rad).
  EXPECT_LE(fast.FindSignal("DoorSensorFast_HingeAngle")->factor, 1e-4);
}

TEST(DoorDbcTest, UltrasonicDistancesAreMotorolaAndRoundTrip) {
  const Message& m = DoorMessage("Ultrasonic_Distance");
  std::vector<double> values(m.signals.size(), 0.0);
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    if (m.signals[i].name.starts_with("Ultrasonic_Distance")) {
      EXPECT_EQ(m.signals[i].byte_order, ByteOrder::kBigEndian);
      values[i] = 0.5 + 0.75 * static_cast<double>(i - 3);  // 0.5 .. 2.75 m
    }
  }
  Expected<Frame> frame = Encode(m, values);
  ASSERT_TRUE(frame) << frame.message();
  DecodedMessage decoded;
  ASSERT_TRUE(Decode(m, *frame, decoded));
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    EXPECT_NEAR(decoded.values[i], values[i], 0.0005) << m.signals[i].name;
  }
}

}  // namespace
}  // namespace activedoor::can
