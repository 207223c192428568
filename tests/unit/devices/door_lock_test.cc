// Door lock and remote control frames: round trips through the database, E2E protection, and
// value tables that must mean what the enums assume.
#include "activedoor/devices/door_lock.h"

#include <gtest/gtest.h>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/remote_control.h"
#include "door_db.h"

namespace activedoor::devices {
namespace {

using testing::DoorDb;
using testing::EditedDb;

TEST(DoorLockStatus, RoundTripsEveryLatchPositionAndTheSwitches) {
  auto codec = DoorLockStatusCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  auto rx = ProtectedReceiver::Create(codec->message());
  ASSERT_TRUE(rx);
  for (auto latch : {LatchPosition::kOpen, LatchPosition::kPreLatch, LatchPosition::kMainLatch,
                     LatchPosition::kReleasing, LatchPosition::kCinching, LatchPosition::kFault}) {
    auto frame = codec->Encode({.latch = latch,
                                .locked = true,
                                .outer_handle = false,
                                .inner_handle = true,
                                .ajar = true});
    ASSERT_TRUE(frame) << frame.message();
    EXPECT_EQ(frame->id, 321u);
    EXPECT_NE(rx->Check(*frame, 0).status, can::E2eStatus::kError) << "CRC of the data ID";
    DoorLockStatus out;
    ASSERT_TRUE(codec->Decode(*frame, out));
    EXPECT_EQ(out.latch, latch) << ToString(latch);
    EXPECT_TRUE(out.locked);
    EXPECT_FALSE(out.outer_handle);
    EXPECT_TRUE(out.inner_handle);
    EXPECT_TRUE(out.ajar);
  }
}

TEST(DoorLockStatus, LatchStateOutsideTheValueTableIsADecodeError) {
  auto codec = DoorLockStatusCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({.latch = LatchPosition::kOpen});
  ASSERT_TRUE(frame);
  can::InsertRaw(*codec->message().FindSignal("DoorLockSt_LatchState"), 6,
                 {frame->data.data(), frame->size});  // raw 6: no label
  DoorLockStatus out;
  auto s = codec->Decode(*frame, out);
  EXPECT_FALSE(s);
}

TEST(DoorLockStatus, RenumberedValueTableIsACreateErrorNamingTheValue) {
  const can::Database db =
      EditedDb("2 \"MainLatch\" 3 \"Releasing\"", "2 \"Releasing\" 3 \"MainLatch\"");
  auto codec = DoorLockStatusCodec::Create(db);
  ASSERT_FALSE(codec);
  EXPECT_NE(codec.message().find("DoorLockSt_LatchState value 2 is 'Releasing', expected "
                                 "'MainLatch'"),
            std::string::npos)
      << codec.message();
}

TEST(DoorLockCommand, RoundTripsEveryRequest) {
  auto codec = DoorLockCommandCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  for (auto r : {LockRequestCode::kNone, LockRequestCode::kRelease, LockRequestCode::kCinch,
                 LockRequestCode::kLock, LockRequestCode::kUnlock}) {
    auto frame = codec->Encode(r);
    ASSERT_TRUE(frame) << frame.message();
    EXPECT_EQ(frame->id, 320u);
    LockRequestCode out = LockRequestCode::kNone;
    ASSERT_TRUE(codec->Decode(*frame, out));
    EXPECT_EQ(out, r) << ToString(r);
  }
}

TEST(RemoteButtons, RoundTripsEveryButtonAndSource) {
  auto codec = RemoteButtonsCodec::Create(DoorDb());
  ASSERT_TRUE(codec) << codec.message();
  const RemoteButtons pressed[] = {
      {.auto_open = true, .source = ButtonSource::kRemoteKey},
      {.auto_close = true, .source = ButtonSource::kInteriorButton},
      {.push_open = true, .source = ButtonSource::kExteriorButton},
      {.push_close = true, .source = ButtonSource::kRemoteKey},
      {.emergency = true, .source = ButtonSource::kInteriorButton},
      {},
  };
  for (const RemoteButtons& b : pressed) {
    auto frame = codec->Encode(b);
    ASSERT_TRUE(frame) << frame.message();
    EXPECT_EQ(frame->id, 16u);
    RemoteButtons out;
    ASSERT_TRUE(codec->Decode(*frame, out));
    EXPECT_EQ(out, b) << ToString(b.source);
  }
}

TEST(RemoteButtons, SourceOutsideTheValueTableIsADecodeError) {
  auto codec = RemoteButtonsCodec::Create(DoorDb());
  ASSERT_TRUE(codec);
  auto frame = codec->Encode({});
  ASSERT_TRUE(frame);
  can::InsertRaw(*codec->message().FindSignal("Buttons_Source"), 5,
                 {frame->data.data(), frame->size});
  RemoteButtons out;
  EXPECT_FALSE(codec->Decode(*frame, out));
}

TEST(RemoteButtons, MissingSourceLabelIsACreateError) {
  const can::Database db = EditedDb(" 3 \"ExteriorButton\"", "");
  auto codec = RemoteButtonsCodec::Create(db);
  ASSERT_FALSE(codec);
  EXPECT_NE(codec.message().find("Buttons_Source value 3 is missing"), std::string::npos)
      << codec.message();
}

}  // namespace
}  // namespace activedoor::devices
