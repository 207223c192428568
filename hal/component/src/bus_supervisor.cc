#include "activedoor/hal/bus_supervisor.h"

#include "activedoor/hal/device_channel.h"

namespace activedoor::hal {

void BusSupervisor::Drain(std::int64_t now_ns, int max_frames, HealthSink& health,
                          const std::function<void(const can::Frame&)>& on_frame) {
  for (int i = 0; i < max_frames; ++i) {
    auto received = bus_->Receive();
    if (!received) {
      health.Report(fault_code_, "CAN receive on " + interface_ + ": " + received.message());
      return;
    }
    if (!*received) return;
    if ((*received)->is_error()) {
      OnControllerEvent(*(*received)->error, now_ns, health);
      continue;
    }
    on_frame((*received)->frame);
  }
}

void BusSupervisor::OnControllerEvent(const can::ErrorEvent& event, std::int64_t now_ns,
                                      HealthSink& health) {
  const std::string on = "CAN controller on " + interface_;
  if (event.bus_off()) {
    bus_off_.OnBusOff(now_ns);
    return;  // Watch reports it, once per attempt
  }
  if (event.restarted()) {
    bus_off_.OnRestarted(now_ns);
    error_passive_ = false;
    health.log().Info(on + " restarted after bus-off (attempt " +
                      std::to_string(bus_off_.attempts()) + ")");
    health.Clear(fault_code_);
    return;
  }
  if (event.error_passive()) {
    if (error_passive_) return;
    error_passive_ = true;
    health.log().Warn(on + " is error-passive (" + can::Describe(event) +
                      "): still on the bus, the E2E checks watch the frames");
    return;
  }
  if (event.Has(can::ErrorClass::kController) &&
      (event.controller & can::kBackToErrorActive) != 0 && error_passive_) {
    error_passive_ = false;
    health.log().Info(on + " is error-active again");
  }
}

void BusSupervisor::Watch(std::int64_t now_ns, HealthSink& health) {
  using State = can::BusOffPolicy::State;
  if (bus_off_.ShouldRetry(now_ns)) {
    if (auto s = bus_->RestartController(); !s) {
      health.log().Warn(s.message());  // counts as an unconfirmed attempt
    }
  }
  const State state = bus_off_.state();
  if (state == State::kBusOn) return;
  // The same text while nothing changes: a fault is logged and published only when new.
  const std::string on = "CAN controller on " + interface_;
  if (state == State::kGaveUp) {
    health.Report(fault_code_, on + ": bus lost, " + std::to_string(bus_off_.attempts()) +
                                   " restarts after bus-off failed; drives in safe state");
  } else {
    health.Report(fault_code_,
                  on + " bus-off: nothing sent, restart " +
                      std::to_string(bus_off_.attempts() + (state == State::kWaiting)) +
                      " pending; drives in safe state");
  }
}

bool BusSupervisor::Send(const can::Expected<can::Frame>& frame, const can::Message& message,
                         HealthSink& health) {
  if (!bus_off_.may_transmit()) return false;
  if (!frame) {
    health.Report(fault_code_, frame.message());
    return false;
  }
  const std::string what = "CAN send of " + Describe(message) + " on " + interface_ + ": ";
  auto sent = bus_->Send(frame.value());
  if (!sent) {
    health.Report(fault_code_, what + sent.message());
    return false;
  }
  if (*sent == can::SendOutcome::kWouldBlock) {
    health.Report(fault_code_, what + "transmit queue full");
    return false;
  }
  return true;
}

}  // namespace activedoor::hal
