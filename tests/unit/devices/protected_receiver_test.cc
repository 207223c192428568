// The receiver side: E2E check, release, freshness.
#include "activedoor/devices/protected_receiver.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "activedoor/can/e2e_protector.h"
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

TEST(ProtectedReceiver, FramesOfTheWrongLengthAreErrorsAndNeverReachValid) {
  Fixture f;
  // The next FD length up, with a CRC that covers all of it: only the length is wrong.
  const auto longer = *can::PaddedFdSize(static_cast<std::uint8_t>(f.codec.message().size + 1));
  for (int i = 0; i < 20; ++i) {
    auto frame = f.codec.Encode({.angle_valid = true, .hinge_angle = 0.3});
    frame->size = longer;
    ASSERT_TRUE(can::E2eRefreshCrc(f.codec.message(), *frame));
    const can::E2eResult r = f.rx.Check(*frame, i * kMs);
    EXPECT_EQ(r.status, can::E2eStatus::kError) << i;
    EXPECT_FALSE(r.released) << i;
    EXPECT_EQ(f.rx.last_shape(), FrameShape::kWrongLength);
  }
  EXPECT_EQ(f.rx.state(), can::E2eState::kNoData);
  EXPECT_EQ(f.rx.checker().counters().error, 20u);
}

TEST(ProtectedReceiver, MalformedFrameCountsAsAnErrorForAValidStream) {
  Fixture f;
  for (int i = 0; i < 6; ++i) f.Send(i * kMs);
  ASSERT_EQ(f.rx.state(), can::E2eState::kValid);
  // Two classic frames with the right id, bytes and CRC: max_error_valid = 1, so the second
  // error leaves VALID.
  for (int i = 6; i < 8; ++i) {
    auto frame = f.codec.Encode({.angle_valid = true});
    frame->fd = false;
    frame->bitrate_switch = false;
    frame->size = std::min<std::uint8_t>(frame->size, can::kMaxClassicSize);
    ASSERT_TRUE(can::E2eRefreshCrc(f.codec.message(), *frame));
    EXPECT_FALSE(f.rx.Check(*frame, i * kMs).released);
    EXPECT_EQ(f.rx.last_shape(), FrameShape::kWrongFormat);
  }
  EXPECT_EQ(f.rx.state(), can::E2eState::kInvalid);
  f.Send(8 * kMs);
  EXPECT_EQ(f.rx.last_shape(), FrameShape::kOk);
}

TEST(ProtectedReceiver, UnprotectedMessageIsAnError) {
  can::Message m;
  m.name = "Plain";
  auto rx = ProtectedReceiver::Create(m);
  EXPECT_FALSE(rx);
}

}  // namespace
}  // namespace activedoor::devices
