#include "activedoor/can/in_process_bus.h"

#include <algorithm>
#include <deque>
#include <mutex>
#include <utility>

namespace activedoor::can {

const char* ToString(ControllerState state) {
  switch (state) {
    case ControllerState::kErrorActive:
      return "error-active";
    case ControllerState::kErrorPassive:
      return "error-passive";
    case ControllerState::kBusOff:
      return "bus-off";
  }
  return "?";
}

struct InProcessEndpoint::Queue {
  EndpointOptions options;
  std::deque<ReceivedFrame> frames;
  std::uint64_t overflows = 0;
  ControllerState controller = ControllerState::kErrorActive;
  int restarts = 0;
};

struct InProcessBus::State {
  mutable std::mutex mutex;
  std::int64_t now_ns = 0;
  Tap tap;
  std::vector<std::weak_ptr<InProcessEndpoint::Queue>> endpoints;
  std::uint64_t frames_on_wire = 0;

  // Appends to a queue, counting an overflow when it is full. Caller holds the mutex.
  static void Deliver(InProcessEndpoint::Queue& queue, ReceivedFrame received) {
    if (queue.frames.size() >= queue.options.queue_capacity) {
      ++queue.overflows;
      return;
    }
    queue.frames.push_back(std::move(received));
  }

  // The live endpoint `index`, or null. Caller holds the mutex.
  std::shared_ptr<InProcessEndpoint::Queue> Endpoint(std::size_t index) const {
    std::size_t live = 0;
    for (const auto& weak : endpoints) {
      auto queue = weak.lock();
      if (!queue) continue;
      if (live++ == index) return queue;
    }
    return nullptr;
  }

  // An error event to one endpoint, if its mask selects it. Caller holds the mutex.
  void DeliverError(InProcessEndpoint::Queue& queue, const ErrorEvent& event) const {
    if ((queue.options.error_mask & event.classes) == 0) return;
    ReceivedFrame received;
    received.kernel_stamp_ns = now_ns;
    received.error = event;
    Deliver(queue, std::move(received));
  }
};

InProcessBus::InProcessBus() : state_(std::make_shared<State>()) {}

std::unique_ptr<InProcessEndpoint> InProcessBus::Connect(const EndpointOptions& options) {
  auto queue = std::make_shared<InProcessEndpoint::Queue>();
  queue->options = options;
  {
    std::lock_guard lock(state_->mutex);
    auto& list = state_->endpoints;
    list.erase(std::remove_if(list.begin(), list.end(), [](auto& w) { return w.expired(); }),
               list.end());
    list.push_back(queue);
  }
  return std::unique_ptr<InProcessEndpoint>(new InProcessEndpoint(state_, std::move(queue)));
}

void InProcessBus::set_now(std::int64_t now_ns) {
  std::lock_guard lock(state_->mutex);
  state_->now_ns = now_ns;
}

std::int64_t InProcessBus::now() const {
  std::lock_guard lock(state_->mutex);
  return state_->now_ns;
}

void InProcessBus::set_tap(Tap tap) {
  std::lock_guard lock(state_->mutex);
  state_->tap = std::move(tap);
}

void InProcessBus::InjectError(const ErrorEvent& event) {
  std::lock_guard lock(state_->mutex);
  for (auto& weak : state_->endpoints) {
    auto queue = weak.lock();
    if (!queue || (queue->options.error_mask & event.classes) == 0) continue;
    ReceivedFrame received;
    received.kernel_stamp_ns = state_->now_ns;
    received.error = event;
    State::Deliver(*queue, std::move(received));
  }
}

std::uint64_t InProcessBus::frames_on_wire() const {
  std::lock_guard lock(state_->mutex);
  return state_->frames_on_wire;
}

bool InProcessBus::SetControllerState(std::size_t index, ControllerState state) {
  std::lock_guard lock(state_->mutex);
  auto queue = state_->Endpoint(index);
  if (!queue) return false;
  if (queue->controller == state) return true;
  ErrorEvent event;
  switch (state) {
    case ControllerState::kErrorPassive:
      event.classes = ErrorClass::kController | ErrorClass::kCounters;
      event.controller = kTxPassive | kRxPassive;
      event.tx_error_count = 128;
      event.rx_error_count = 128;
      break;
    case ControllerState::kBusOff:
      event.classes = static_cast<std::uint32_t>(ErrorClass::kBusOff);
      queue->frames.clear();  // what the controller held is gone with it
      break;
    case ControllerState::kErrorActive:
      event.classes = static_cast<std::uint32_t>(ErrorClass::kController);
      event.controller = kBackToErrorActive;
      break;
  }
  queue->controller = state;
  state_->DeliverError(*queue, event);
  return true;
}

ControllerState InProcessBus::controller_state(std::size_t index) const {
  std::lock_guard lock(state_->mutex);
  auto queue = state_->Endpoint(index);
  return queue ? queue->controller : ControllerState::kErrorActive;
}

int InProcessBus::restarts(std::size_t index) const {
  std::lock_guard lock(state_->mutex);
  auto queue = state_->Endpoint(index);
  return queue ? queue->restarts : 0;
}

InProcessEndpoint::InProcessEndpoint(std::shared_ptr<InProcessBus::State> state,
                                     std::shared_ptr<Queue> queue)
    : state_(std::move(state)), queue_(std::move(queue)) {}

InProcessEndpoint::~InProcessEndpoint() = default;  // the bus holds only a weak reference

Expected<SendOutcome> InProcessEndpoint::Send(const Frame& frame) {
  if (Status valid = ValidateFrame(frame); !valid) {
    return Error{"in-process bus: " + valid.message()};
  }
  if (frame.fd && !queue_->options.fd_frames) {
    return Error{"in-process bus: frame " + FormatId(frame.id, frame.extended) +
                 " is CAN FD but this endpoint carries classic CAN only"};
  }
  std::lock_guard lock(state_->mutex);
  if (queue_->controller == ControllerState::kBusOff) {
    return Error{"in-process bus: frame " + FormatId(frame.id, frame.extended) +
                 " not sent: the controller is bus-off"};
  }
  Frame wire = frame;
  if (state_->tap && !state_->tap(wire)) return SendOutcome::kSent;  // lost on the wire
  ++state_->frames_on_wire;
  for (auto& weak : state_->endpoints) {
    auto queue = weak.lock();
    if (!queue || queue == queue_) continue;
    if (queue->controller == ControllerState::kBusOff) continue;  // off the bus: hears nothing
    if (wire.fd && !queue->options.fd_frames) continue;
    if (!PassesAny(queue->options.filters, wire)) continue;
    ReceivedFrame received;
    received.frame = wire;
    received.kernel_stamp_ns = state_->now_ns;
    InProcessBus::State::Deliver(*queue, std::move(received));
  }
  return SendOutcome::kSent;
}

Expected<std::optional<ReceivedFrame>> InProcessEndpoint::Receive() {
  std::lock_guard lock(state_->mutex);
  if (queue_->frames.empty()) return std::optional<ReceivedFrame>{};
  ReceivedFrame received = std::move(queue_->frames.front());
  queue_->frames.pop_front();
  return std::optional<ReceivedFrame>(std::move(received));
}

Status InProcessEndpoint::RestartController() {
  std::lock_guard lock(state_->mutex);
  if (queue_->controller != ControllerState::kBusOff) return Status::Ok();
  queue_->controller = ControllerState::kErrorActive;
  ++queue_->restarts;
  ErrorEvent event;
  event.classes = static_cast<std::uint32_t>(ErrorClass::kRestarted);
  state_->DeliverError(*queue_, event);
  return Status::Ok();
}

std::size_t InProcessEndpoint::pending() const {
  std::lock_guard lock(state_->mutex);
  return queue_->frames.size();
}

std::uint64_t InProcessEndpoint::overflows() const {
  std::lock_guard lock(state_->mutex);
  return queue_->overflows;
}

}  // namespace activedoor::can
