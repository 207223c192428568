// Sensor node frames: round trips through the codecs generated from the database.
#include "activedoor/devices/sensor_node.h"

#include <gtest/gtest.h>

#include <cmath>

#include "activedoor/can/codec.h"
#include "door_db.h"

namespace activedoor::devices {
namespace {

using testing::DoorDb;

TEST(SensorNodeFast, RoundTripsAngleAccelTouchAndFlags) {
  auto codec = SensorNodeFastCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  auto frame = codec->Encode({.touch = true,
                              .angle_valid = true,
                              .accel_valid = false,
                              .hinge_angle = 1.2345,
                              .accel = -2.5,
                              .sample_age = 120.0});
  ASSERT_TRUE(frame) << frame.message();
  EXPECT_EQ(frame->id, 288u);
  SensorNodeFast out;
  ASSERT_TRUE(codec->Decode(*frame, out));
  EXPECT_TRUE(out.touch);
  EXPECT_TRUE(out.angle_valid);
  EXPECT_FALSE(out.accel_valid);
  EXPECT_NEAR(out.hinge_angle, 1.2345, 1e-4);
  EXPECT_NEAR(out.accel, -2.5, 5e-4);
  EXPECT_NEAR(out.sample_age, 120.0, 1e-9);
}

TEST(SensorNodeFast, AngleOutsideTheDatabaseRangeIsAnError) {
  auto codec = SensorNodeFastCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({.hinge_angle = 3.0});
  ASSERT_FALSE(frame);
  EXPECT_NE(frame.message().find("DoorSensorFast_HingeAngle"), std::string::npos)
      << frame.message();
}

TEST(SensorNodeSlow, RoundTripsInclination) {
  auto codec = SensorNodeSlowCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  auto frame =
      codec->Encode({.inclination_valid = true, .pitch = 5.0, .roll = -3.0, .temperature = 20.0});
  ASSERT_TRUE(frame) << frame.message();
  EXPECT_EQ(frame->id, 336u);
  SensorNodeSlow out;
  ASSERT_TRUE(codec->Decode(*frame, out));
  EXPECT_TRUE(out.inclination_valid);
  EXPECT_NEAR(out.pitch, 5.0, 1e-6);
  EXPECT_NEAR(out.roll, -3.0, 1e-6);
  EXPECT_NEAR(out.temperature, 20.0, 1e-9);
}

TEST(SensorNodeFast, DatabaseWithAnotherLayoutIsACreateErrorNamingSignalAndField) {
  // The codec is compiled from hal/door.dbc; a database that scales the angle differently would
  // be decoded wrongly by it, so it is refused up front.
  const can::Database db = testing::EditedDb("DoorSensorFast_HingeAngle : 32|16@1+ (0.0001,-0.5)",
                                             "DoorSensorFast_HingeAngle : 32|16@1+ (0.0002,-0.5)");
  auto codec = SensorNodeFastCodec::Create(db);
  ASSERT_FALSE(codec);
  EXPECT_NE(codec.message().find("edited.dbc:"), std::string::npos) << codec.message();
  EXPECT_NE(codec.message().find("factor is 0.0002 in the database, 0.0001 in the generated codec"),
            std::string::npos)
      << codec.message();
}

TEST(SensorNodeFast, RejectedFrameIsReportedInTheWordsOfTheDatabaseDecoder) {
  auto codec = SensorNodeFastCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({.hinge_angle = 1.0});
  ASSERT_TRUE(frame);
  can::Frame out_of_range = *frame;
  out_of_range.data[4] = out_of_range.data[5] = 0xFF;  // raw 65535: 6.05 rad > 2.5
  can::Frame short_frame = *frame;
  short_frame.size = 8;
  for (const can::Frame& bad : {out_of_range, short_frame}) {
    can::DecodedMessage generic;
    const can::Status expected = can::Decode(codec->message(), bad, generic);
    ASSERT_FALSE(expected);
    SensorNodeFast out;
    const can::Status got = codec->Decode(bad, out);
    ASSERT_FALSE(got);
    EXPECT_EQ(got.message(), expected.message());
  }
}

TEST(SensorNodeSlow, IntegerAndFloatSignalsAreRoundedAndRangeCheckedLikeTheDatabase) {
  auto codec = SensorNodeSlowCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  // Temperature is an integer signal (1 degC per raw step): 20.4 is sent as 20.
  auto frame = codec->Encode({.temperature = 20.4});
  ASSERT_TRUE(frame) << frame.message();
  SensorNodeSlow out;
  ASSERT_TRUE(codec->Decode(*frame, out));
  EXPECT_EQ(out.temperature, 20.0);
  struct Bad {
    SensorNodeSlow value;
    const char* signal;
  };
  const Bad bad[] = {{{.temperature = 125.6}, "DoorSensorSlow_Temperature"},
                     {{.pitch = 90.5}, "DoorSensorSlow_Pitch"},
                     {{.roll = -1e39}, "DoorSensorSlow_Roll"},  // beyond any float too
                     {{.pitch = std::nan("")}, "DoorSensorSlow_Pitch"}};
  for (const Bad& b : bad) {
    auto refused = codec->Encode(b.value);
    ASSERT_FALSE(refused) << b.signal;
    EXPECT_NE(refused.message().find(b.signal), std::string::npos) << refused.message();
  }
}

}  // namespace
}  // namespace activedoor::devices
