// The one interface the hal and the simulated ECUs use to talk to a bus, so the same codec,
// E2E checks and timeouts run on SocketCAN and on the in-process bus of lock-step simulation.
#pragma once

#include <optional>

#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

// A send that did not fail: queued for the wire, or refused because the transmit queue is
// full right now (EAGAIN / ENOBUFS). A full queue is a normal outcome the caller decides on.
enum class SendOutcome { kSent, kWouldBlock };

class CanBus {
 public:
  virtual ~CanBus() = default;

  // Queues one frame. Errors: an invalid frame, a frame the endpoint cannot carry (FD on a
  // classic endpoint), a failed device.
  virtual Expected<SendOutcome> Send(const Frame& frame) = 0;

  // Never blocks: the next received frame or error event, nullopt if none is waiting.
  virtual Expected<std::optional<ReceivedFrame>> Receive() = 0;

  // Restarts the CAN controller after bus-off (the caller's BusOffPolicy decides when). Ok
  // means the restart was requested; the controller confirms with an ErrorClass::kRestarted
  // event. Errors name the interface and why (no permission, no such interface).
  virtual Status RestartController() = 0;
};

}  // namespace activedoor::can
