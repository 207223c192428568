#include "activedoor/sim/ecus/bus_exchange.h"

namespace activedoor::sim::ecus {
namespace {

constexpr int kMaxFramesPerCycle = 256;  // bounds one drain; the rest waits for the next cycle

}  // namespace

void ExchangeFrames(can::CanBus& bus, const std::string& interface, DoorEcuSimulator& simulator,
                    std::int64_t now_ns, std::vector<can::Frame>& received,
                    const std::function<void(ExchangeError, std::string)>& report) {
  received.clear();
  for (int i = 0; i < kMaxFramesPerCycle; ++i) {
    auto r = bus.Receive();
    if (!r) {
      report(ExchangeError::kBus, "CAN receive on " + interface + ": " + r.message());
      break;
    }
    if (!*r) break;
    if ((*r)->is_error()) continue;
    received.push_back((*r)->frame);
  }
  auto frames = simulator.Step(now_ns, received);
  if (!frames) {
    report(ExchangeError::kEncode, frames.message());
    return;
  }
  for (const can::Frame& f : *frames) {
    auto sent = bus.Send(f);
    if (!sent) {
      report(ExchangeError::kBus, "CAN send on " + interface + ": " + sent.message());
    } else if (*sent == can::SendOutcome::kWouldBlock) {
      report(ExchangeError::kBus, "CAN send on " + interface + ": transmit queue full");
    }
  }
}

}  // namespace activedoor::sim::ecus
