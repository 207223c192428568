// The hal's CAN bus: draining it, sending on it, and its controller's error events (SocketCAN
// delivers them as error frames):
//   error-passive   still on the bus: logged once when entered and once when back to
//                   error-active, no fault (frames still flow; if they stop or go bad, the
//                   channels' E2E checks and timeouts act as for any sender)
//   bus-off         the bus fault "bus-off"; nothing is sent (the drives' 5 ms command timeout
//                   puts them in safe torque off, the gate blocks on the stale sensors), and
//                   can::BusOffPolicy restarts the controller (CanBus::RestartController:
//                   rtnetlink on SocketCAN) after a backoff of 50 ms doubling to 1 s
//   restarted       the controller confirms: the fault clears, sending resumes; the receivers
//                   re-validate through their E2E windows before the gate passes torque again
//   gave up         after 5 restarts each followed by another bus-off (or not confirmed):
//                   "bus lost", stays until the hal is configured again
// Send and receive errors are the same fault. Time is passed in.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "activedoor/can/bus_off_policy.h"
#include "activedoor/can/can_bus.h"
#include "activedoor/can/database.h"
#include "activedoor/can/error_event.h"
#include "activedoor/hal/health_sink.h"

namespace activedoor::hal {

class BusSupervisor {
 public:
  BusSupervisor(std::unique_ptr<can::CanBus> bus, std::string interface, std::uint32_t fault_code)
      : bus_(std::move(bus)), interface_(std::move(interface)), fault_code_(fault_code) {}

  // Up to `max_frames` received frames to `on_frame`; controller events handled here.
  void Drain(std::int64_t now_ns, int max_frames, HealthSink& health,
             const std::function<void(const can::Frame&)>& on_frame);
  // Once per cycle: a due controller restart, and the bus-off fault while it lasts.
  void Watch(std::int64_t now_ns, HealthSink& health);
  // Sends `frame` of `message` unless bus-off; an encode or send failure is the bus fault.
  // False when nothing went out.
  bool Send(const can::Expected<can::Frame>& frame, const can::Message& message,
            HealthSink& health);
  bool may_transmit() const { return bus_off_.may_transmit(); }

 private:
  void OnControllerEvent(const can::ErrorEvent& event, std::int64_t now_ns, HealthSink& health);

  std::unique_ptr<can::CanBus> bus_;
  std::string interface_;
  std::uint32_t fault_code_;
  can::BusOffPolicy bus_off_;
  bool error_passive_ = false;  // the controller reported error-passive, not yet active again
};

}  // namespace activedoor::hal
