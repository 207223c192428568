// The door lock (DoorLock): its status every 20 ms (latch switches, lock state, handles) and
// the request the hal sends it every 20 ms, typed and packed by the codecs generated from the
// signal database, with E2E protection. Both codecs check on Create that the database's value
// tables (VAL_) carry the meanings the enums below assume, so a renumbered DBC is an error, not a
// wrong latch.
#pragma once

#include <cstddef>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

// VAL_ DoorLockSt_LatchState, in raw-value order.
enum class LatchPosition {
  kOpen,       // 0 "Open": the door is free
  kPreLatch,   // 1 "PreLatch": caught in the first stage (a cinch pulls it home)
  kMainLatch,  // 2 "MainLatch": fully closed and held
  kReleasing,  // 3 "Releasing": the release actuator is opening the pawl
  kCinching,   // 4 "Cinching": the cinch drive pulls the door from pre- to main latch
  kFault,      // 5 "Fault"
};
const char* ToString(LatchPosition latch);

// VAL_ DoorLockCmd_Request, in raw-value order.
enum class LockRequestCode { kNone, kRelease, kCinch, kLock, kUnlock };
const char* ToString(LockRequestCode request);

struct DoorLockStatus {
  LatchPosition latch = LatchPosition::kOpen;
  bool locked = false;        // handles have no effect
  bool outer_handle = false;  // pulled
  bool inner_handle = false;
  bool ajar = false;  // door-ajar switch open
  bool operator==(const DoorLockStatus&) const = default;
};

// Codec of DoorLock_Status. `db` must outlive it.
class DoorLockStatusCodec {
 public:
  // Errors: message or signal missing, not E2E-protected, a value table that differs.
  static can::Expected<DoorLockStatusCodec> Create(const can::Database& db);
  can::Expected<can::Frame> Encode(const DoorLockStatus& status);  // protected
  can::Status Decode(const can::Frame& frame, DoorLockStatus& out);
  const can::Message& message() const { return *message_; }

 private:
  DoorLockStatusCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

// Codec of DoorLock_Command. `db` must outlive it.
class DoorLockCommandCodec {
 public:
  static can::Expected<DoorLockCommandCodec> Create(const can::Database& db);
  can::Expected<can::Frame> Encode(LockRequestCode request);  // protected
  can::Status Decode(const can::Frame& frame, LockRequestCode& out);
  const can::Message& message() const { return *message_; }

 private:
  DoorLockCommandCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

}  // namespace activedoor::devices
