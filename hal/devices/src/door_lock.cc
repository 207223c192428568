#include "activedoor/devices/door_lock.h"

#include "activedoor/can/door_codec.h"
#include "codec_binding.h"

namespace activedoor::devices {
namespace {

namespace door = can::door;
using Latch = door::DoorLockStatus::LatchState;
using Request = door::DoorLockCommand::Request;

constexpr const char* kLatchLabels[] = {"Open",      "PreLatch", "MainLatch",
                                        "Releasing", "Cinching", "Fault"};
constexpr const char* kRequestLabels[] = {"None", "Release", "Cinch", "Lock", "Unlock"};

// The enums of this header are the VAL_ tables of hal/door.dbc, value for value: a renumbered
// table fails here at build time (and a database loaded at run time fails CheckLayout).
static_assert(static_cast<int>(Latch::kOpen) == static_cast<int>(LatchPosition::kOpen) &&
              static_cast<int>(Latch::kPreLatch) == static_cast<int>(LatchPosition::kPreLatch) &&
              static_cast<int>(Latch::kMainLatch) == static_cast<int>(LatchPosition::kMainLatch) &&
              static_cast<int>(Latch::kReleasing) == static_cast<int>(LatchPosition::kReleasing) &&
              static_cast<int>(Latch::kCinching) == static_cast<int>(LatchPosition::kCinching) &&
              static_cast<int>(Latch::kFault) == static_cast<int>(LatchPosition::kFault));
static_assert(static_cast<int>(Request::kNone) == static_cast<int>(LockRequestCode::kNone) &&
              static_cast<int>(Request::kRelease) == static_cast<int>(LockRequestCode::kRelease) &&
              static_cast<int>(Request::kCinch) == static_cast<int>(LockRequestCode::kCinch) &&
              static_cast<int>(Request::kLock) == static_cast<int>(LockRequestCode::kLock) &&
              static_cast<int>(Request::kUnlock) == static_cast<int>(LockRequestCode::kUnlock));

}  // namespace

const char* ToString(LatchPosition latch) {
  const auto i = static_cast<std::size_t>(latch);
  return i < std::size(kLatchLabels) ? kLatchLabels[i] : "?";
}

const char* ToString(LockRequestCode request) {
  const auto i = static_cast<std::size_t>(request);
  return i < std::size(kRequestLabels) ? kRequestLabels[i] : "?";
}

can::Expected<DoorLockStatusCodec> DoorLockStatusCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::DoorLockStatus::layout());
  if (!message) return can::Error{message.message()};
  return DoorLockStatusCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> DoorLockStatusCodec::Encode(const DoorLockStatus& status) {
  door::DoorLockStatus out;
  out.latch_state = static_cast<Latch>(status.latch);
  out.locked = status.locked;
  out.outer_handle = status.outer_handle;
  out.inner_handle = status.inner_handle;
  out.ajar = status.ajar;
  return detail::PackProtected(*message_, out, protector_);
}

can::Status DoorLockStatusCodec::Decode(const can::Frame& frame, DoorLockStatus& out) {
  // Unpack rejects raw values outside the value table, so the cast is in range.
  door::DoorLockStatus in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  out.latch = static_cast<LatchPosition>(in.latch_state);
  out.locked = in.locked;
  out.outer_handle = in.outer_handle;
  out.inner_handle = in.inner_handle;
  out.ajar = in.ajar;
  return {};
}

can::Expected<DoorLockCommandCodec> DoorLockCommandCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::DoorLockCommand::layout());
  if (!message) return can::Error{message.message()};
  return DoorLockCommandCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> DoorLockCommandCodec::Encode(LockRequestCode request) {
  door::DoorLockCommand out;
  out.request = static_cast<Request>(request);
  return detail::PackProtected(*message_, out, protector_);
}

can::Status DoorLockCommandCodec::Decode(const can::Frame& frame, LockRequestCode& out) {
  door::DoorLockCommand in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  out = static_cast<LockRequestCode>(in.request);
  return {};
}

}  // namespace activedoor::devices
