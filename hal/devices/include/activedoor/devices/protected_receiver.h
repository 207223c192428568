// Receiver side of one E2E-protected message: the E2E check of every frame and the freshness
// of the last released one. Time is passed in (ns on the caller's clock).
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/can/database.h"
#include "activedoor/can/e2e_checker.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

// Why a frame of the message's id cannot be this message, checked before any E2E field is read.
enum class FrameShape { kOk, kWrongFormat, kWrongLength };

const char* ToString(FrameShape shape);

// The frame's CAN / CAN FD format and its length against what the database declares.
FrameShape CheckShape(const can::Message& message, const can::Frame& frame);

class ProtectedReceiver {
 public:
  // Errors: the message is not E2E-protected or has no cycle time. The timeout is
  // `timeout_cycles` cycle times of the message.
  static can::Expected<ProtectedReceiver> Create(const can::Message& message,
                                                 int timeout_cycles = 3);
  // As Create, with the timeout given in ns (> 0) instead of whole cycle times: for a 1 ms
  // frame, 1.5 ms tolerates one late or lost frame and times out on the second.
  static can::Expected<ProtectedReceiver> CreateWithTimeout(const can::Message& message,
                                                            std::int64_t timeout_ns);

  // Checks one received frame of this message; its data may be used iff `released`. Format
  // and length come first: a frame of the wrong shape is a kError for the state machine and
  // its bytes are never handed to the E2E check (see last_shape()).
  can::E2eResult Check(const can::Frame& frame, std::int64_t now_ns);
  // The shape verdict of the last Check.
  FrameShape last_shape() const { return last_shape_; }
  // Call every receive cycle: a timeout result when the sender went silent.
  std::optional<can::E2eResult> Poll(std::int64_t now_ns);
  // True while the E2E state is VALID and the last released frame is at most one timeout old.
  bool valid(std::int64_t now_ns) const;
  can::E2eState state() const { return checker_.state(); }
  const can::Message& message() const { return *message_; }
  const can::E2eChecker& checker() const { return checker_; }

 private:
  ProtectedReceiver(const can::Message& message, can::E2eChecker checker)
      : message_(&message), checker_(checker) {}

  const can::Message* message_;
  can::E2eChecker checker_;
  std::optional<std::int64_t> last_released_ns_;
  FrameShape last_shape_ = FrameShape::kOk;
};

}  // namespace activedoor::devices
