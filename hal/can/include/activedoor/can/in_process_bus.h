// An in-memory CAN bus for lock-step simulation and tests: several endpoints on one bus,
// every frame delivered to all other endpoints (like a wire with loopback off), stamped with
// the bus time the simulation injects. A tap on the wire lets fault scenarios drop or alter
// frames, and error events can be injected, so the codec, E2E checks, timeouts and the
// bus-off policy run exactly as on SocketCAN.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "activedoor/can/can_bus.h"
#include "activedoor/can/error_event.h"
#include "activedoor/can/id_filter.h"

namespace activedoor::can {

// The error state of a simulated CAN controller (ISO 11898-1 fault confinement).
enum class ControllerState {
  kErrorActive,   // normal
  kErrorPassive,  // error counters >= 128: still sends and receives, flags errors passively
  kBusOff,        // TEC > 255: off the bus, sends fail and nothing is received until restarted
};

const char* ToString(ControllerState state);

struct EndpointOptions {
  bool fd_frames = true;                         // may send and receive CAN FD frames
  std::vector<IdFilter> filters;                 // empty: every data frame
  std::uint32_t error_mask = kDefaultErrorMask;  // injected error events that are delivered
  std::size_t queue_capacity = 4096;  // received frames held; beyond it the newest is dropped
};

class InProcessEndpoint;

class InProcessBus {
 public:
  // Called for every frame on the wire; may change it; returns false to drop it. Runs under
  // the bus lock: it must not call back into the bus or its endpoints.
  using Tap = std::function<bool(Frame& frame)>;

  InProcessBus();

  // A new endpoint. Endpoints share the bus state: they stay usable if this object goes first.
  std::unique_ptr<InProcessEndpoint> Connect(const EndpointOptions& options = {});

  // Bus time (ns) stamped on frames sent from now on; the simulation advances it.
  void set_now(std::int64_t now_ns);
  std::int64_t now() const;

  void set_tap(Tap tap);

  // Delivers an error event to every endpoint whose error mask selects one of its classes.
  void InjectError(const ErrorEvent& event);

  // Frames that crossed the wire (after the tap), for bus-load accounting in simulations.
  std::uint64_t frames_on_wire() const;

  // The simulated controller of endpoint `index` (live endpoints in the order they connected)
  // enters `state`; the endpoint gets the error event SocketCAN would deliver (error-passive:
  // kController with tx/rx-passive and the counters at 128; bus-off: kBusOff; error-active
  // again: kController with kBackToErrorActive). False if there is no such endpoint.
  bool SetControllerState(std::size_t index, ControllerState state);
  ControllerState controller_state(std::size_t index) const;
  // RestartController calls of endpoint `index` that restarted it.
  int restarts(std::size_t index) const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

class InProcessEndpoint final : public CanBus {
 public:
  ~InProcessEndpoint() override;
  InProcessEndpoint(const InProcessEndpoint&) = delete;
  InProcessEndpoint& operator=(const InProcessEndpoint&) = delete;

  // Errors too while the simulated controller is bus-off.
  Expected<SendOutcome> Send(const Frame& frame) override;
  Expected<std::optional<ReceivedFrame>> Receive() override;
  // From bus-off: back to error-active, with a kRestarted event; otherwise nothing to do.
  Status RestartController() override;

  std::size_t pending() const;
  // Frames this endpoint lost because its queue was full.
  std::uint64_t overflows() const;

 private:
  friend class InProcessBus;
  struct Queue;
  InProcessEndpoint(std::shared_ptr<InProcessBus::State> state, std::shared_ptr<Queue> queue);

  std::shared_ptr<InProcessBus::State> state_;
  std::shared_ptr<Queue> queue_;
};

}  // namespace activedoor::can
