// Ultrasonic_Distance: round trips through the database (Motorola 12-bit distances, no echo),
// E2E protection and the status value table.
#include "activedoor/devices/ultrasonic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/protected_receiver.h"
#include "door_db.h"

namespace activedoor::devices {
namespace {

using testing::DoorDb;
using testing::EditedDb;

TEST(UltrasonicCodec, RoundTripsDistancesNoEchoAndEveryStatus) {
  auto codec = UltrasonicCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  auto rx = ProtectedReceiver::Create(codec->message());
  ASSERT_TRUE(rx);
  for (auto status : {UltrasonicStatus::kOk, UltrasonicStatus::kBlind, UltrasonicStatus::kDegraded,
                      UltrasonicStatus::kFault}) {
    const UltrasonicDistances in{.distance = {0.123, std::nullopt, 4.0, 0.0}, .status = status};
    auto frame = codec->Encode(in);
    ASSERT_TRUE(frame) << frame.message();
    EXPECT_EQ(frame->id, 304u);
    EXPECT_NE(rx->Check(*frame, 0).status, can::E2eStatus::kError) << "CRC of the data ID";
    UltrasonicDistances out;
    ASSERT_TRUE(codec->Decode(*frame, out));
    EXPECT_EQ(out.status, status) << ToString(status);
    ASSERT_TRUE(out.distance[0] && out.distance[2] && out.distance[3]);
    EXPECT_NEAR(*out.distance[0], 0.123, 0.0005);
    EXPECT_FALSE(out.distance[1]) << "4.095 reads as no echo";
    EXPECT_NEAR(*out.distance[2], 4.0, 0.0005);
    EXPECT_NEAR(*out.distance[3], 0.0, 0.0005);
  }
}

TEST(UltrasonicCodec, DistanceBeyondTheRangeIsClampedNotTurnedIntoNoEcho) {
  auto codec = UltrasonicCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({.distance = {9.0, -1.0, 4.095, std::nullopt}});
  ASSERT_TRUE(frame);
  UltrasonicDistances out;
  ASSERT_TRUE(codec->Decode(*frame, out));
  ASSERT_TRUE(out.distance[0] && out.distance[1] && out.distance[2]);
  EXPECT_NEAR(*out.distance[0], 4.094, 0.0005);
  EXPECT_NEAR(*out.distance[1], 0.0, 0.0005);
  EXPECT_NEAR(*out.distance[2], 4.094, 0.0005);
  EXPECT_FALSE(out.distance[3]);
}

TEST(UltrasonicCodec, FrameWithABadCrcIsAnE2eError) {
  auto codec = UltrasonicCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto rx = ProtectedReceiver::Create(codec->message());
  ASSERT_TRUE(rx);
  auto frame = codec->Encode({.distance = {0.5, 0.6, 0.7, 0.8}});
  ASSERT_TRUE(frame);
  frame->data[3] ^= 0x01;  // a distance bit flipped on the bus
  const can::E2eResult r = rx->Check(*frame, 0);
  EXPECT_EQ(r.status, can::E2eStatus::kError);
  EXPECT_FALSE(r.released);
}

TEST(UltrasonicCodec, StatusOutsideTheValueTableIsADecodeError) {
  auto codec = UltrasonicCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({});
  ASSERT_TRUE(frame);
  can::InsertRaw(*codec->message().FindSignal("Ultrasonic_Status"), 7,
                 {frame->data.data(), frame->size});  // status 7
  UltrasonicDistances out;
  EXPECT_FALSE(codec->Decode(*frame, out));
}

TEST(UltrasonicCodec, RenumberedStatusTableIsACreateErrorNamingTheValue) {
  const can::Database db = EditedDb("1 \"Blind\" 2 \"Degraded\"", "1 \"Degraded\" 2 \"Blind\"");
  auto codec = UltrasonicCodec::Create(db);
  ASSERT_FALSE(codec);
  EXPECT_NE(codec.message().find("Ultrasonic_Status value 1"), std::string::npos)
      << codec.message();
}

}  // namespace
}  // namespace activedoor::devices
