// The receiver side: E2E check, release, freshness.
#include "activedoor/devices/protected_receiver.h"

#include <gtest/gtest.h>

#include "activedoor/devices/sensor_node.h"
#include "door_db.h"

namespace activedoor::devices {
namespace {

using testing::DoorDb;
constexpr std::int64_t kMs = 1'000'000;

struct Fixture {
  SensorNodeFastCodec codec = std::move(*SensorNodeFastCodec::Create(DoorDb()));
  ProtectedReceiver rx = std::move(*ProtectedReceiver::Create(codec.message()));
  can::E2eResult Send(std::int64_t now, bool corrupt = false) {
    auto frame = codec.Encode({.angle_valid = true, .hinge_angle = 0.3});
    if (corrupt) frame->data[2] ^= 0x01;
    return rx.Check(*frame, now);
  }
};

TEST(ProtectedReceiver, BecomesValidAfterEnoughGoodFrames) {
  Fixture f;
  for (int i = 0; i < 4; ++i) f.Send(i * kMs);
  EXPECT_EQ(f.rx.state(), can::E2eState::kValid);
  EXPECT_TRUE(f.rx.valid(4 * kMs));
}

TEST(ProtectedReceiver, FrameWithBadCrcIsNotReleased) {
  Fixture f;
  for (int i = 0; i < 6; ++i) f.Send(i * kMs);
  const can::E2eResult r = f.Send(6 * kMs, /*corrupt=*/true);
  EXPECT_EQ(r.status, can::E2eStatus::kError);
  EXPECT_FALSE(r.released);
}

TEST(ProtectedReceiver, SilentSenderIsNotValidAfterTheTimeout) {
  Fixture f;
  for (int i = 0; i < 6; ++i) f.Send(i * kMs);
  EXPECT_TRUE(f.rx.valid(5 * kMs + 3 * kMs));  // timeout: 3 cycle times of 1 ms
  EXPECT_FALSE(f.rx.valid(5 * kMs + 3 * kMs + 1));
}

TEST(ProtectedReceiver, ExplicitTimeoutToleratesOneLostFrameAndNotTwo) {
  SensorNodeFastCodec codec = std::move(*SensorNodeFastCodec::Create(DoorDb()));
  auto rx = ProtectedReceiver::CreateWithTimeout(codec.message(), 1'500'000);
  ASSERT_TRUE(rx) << rx.message();
  for (int i = 0; i < 6; ++i) rx->Check(*codec.Encode({.angle_valid = true}), i * kMs);
  EXPECT_TRUE(rx->valid(6 * kMs)) << "the frame due at 6 ms is lost: 1 ms old data still holds";
  EXPECT_FALSE(rx->valid(7 * kMs)) << "the second lost frame: stale";
  EXPECT_EQ(rx->checker().config().timeout_ns, 1'500'000);
  EXPECT_FALSE(ProtectedReceiver::CreateWithTimeout(codec.message(), 0));
}

TEST(ProtectedReceiver, UnprotectedMessageIsAnError) {
  can::Message m;
  m.name = "Plain";
  auto rx = ProtectedReceiver::Create(m);
  EXPECT_FALSE(rx);
}

}  // namespace
}  // namespace activedoor::devices
