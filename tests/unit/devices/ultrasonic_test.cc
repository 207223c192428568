// Ultrasonic_Distance: round trips through the database (Motorola 12-bit distances, no echo),
// E2E protection, the status value table, and the array geometry the hal and the sim share.
#include "activedoor/devices/ultrasonic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/ultrasonic_array.h"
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

TEST(UltrasonicArrayGeometry, ClosedDoorPutsTheMountsAtHingePlusDoorFramePosition) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  for (std::size_t i = 0; i < kUltrasonicChannels; ++i) {
    const Vec3 m = g.MountInCar(i, 0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(m[k], kDefaultHingeLower[k] + kDefaultUltrasonicMounts[i].position[k], 1e-12);
    }
  }
  // Channel 1 near the hinge, 4 at the tip.
  EXPECT_LT(g.mounts()[0].position[0], g.mounts()[3].position[0]);
}

TEST(UltrasonicArrayGeometry, OpeningSwingsTheTipOutboardAndKeepsItsDistanceToTheHinge) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  const Vec3 closed = g.MountInCar(3, 0.0);
  const Vec3 open = g.MountInCar(3, 1.0);
  EXPECT_LT(open[1], closed[1] - 0.5) << "left door: outboard is -y";
  EXPECT_LT(open[0], closed[0]);
  const auto dist = [](const Vec3& a, const Vec3& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  EXPECT_NEAR(dist(open, kDefaultHingeLower), dist(closed, kDefaultHingeLower), 1e-9);
  // The echo lies `distance` along the axis, which turned with the door.
  const Vec3 echo = g.EchoPoint(3, 0.5, 1.0);
  EXPECT_NEAR(dist(echo, open), 0.5, 1e-12);
  const Vec3 axis = g.AxisInCar(3, 1.0);
  EXPECT_LT(axis[0], -0.5) << "open by 1 rad the outboard normal points forward";
}

TEST(UltrasonicArrayGeometry, RadiusIsTheConesHalfWidthWithinItsBounds) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  const UltrasonicCone cone;
  EXPECT_NEAR(g.Radius(0.5), 0.5 * std::tan(cone.half_angle), 1e-12);
  EXPECT_EQ(g.Radius(0.01), cone.min_radius);
  EXPECT_EQ(g.Radius(4.0), cone.max_radius);
}

TEST(UltrasonicArrayGeometry, BadInputsAreErrorsNamingWhat) {
  std::array<UltrasonicMount, kUltrasonicChannels> mounts = kDefaultUltrasonicMounts;
  mounts[2].axis = {0, 0, 0};
  auto g = UltrasonicArrayGeometry::Create(mounts, kDefaultHingeLower, kDefaultHingeUpper, {});
  ASSERT_FALSE(g);
  EXPECT_NE(g.message().find("channel 3"), std::string::npos) << g.message();
  auto h = UltrasonicArrayGeometry::Create(kDefaultUltrasonicMounts, kDefaultHingeLower,
                                           kDefaultHingeLower, {});
  ASSERT_FALSE(h);
  EXPECT_NE(h.message().find("hinge"), std::string::npos) << h.message();
}

TEST(ParseNumbers, ReadsTheDefaultsBackAndNamesABadToken) {
  auto mounts = ParseNumbers(DefaultUltrasonicMountsText(), 12, "ultrasonic_mounts");
  ASSERT_TRUE(mounts) << mounts.message();
  EXPECT_EQ((*mounts)[9], kDefaultUltrasonicMounts[3].position[0]);
  EXPECT_EQ((*mounts)[11], kDefaultUltrasonicMounts[3].position[2]);
  auto bad = ParseNumbers("1 2 x", 3, "ultrasonic_axes");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("ultrasonic_axes: 'x'"), std::string::npos) << bad.message();
  auto few = ParseNumbers("1, 2", 3, "hinge_axis");
  ASSERT_FALSE(few);
  EXPECT_NE(few.message().find("expected 3"), std::string::npos) << few.message();
}

}  // namespace
}  // namespace activedoor::devices
