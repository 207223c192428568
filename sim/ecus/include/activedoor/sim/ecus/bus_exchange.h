// One cycle of the simulated door ECUs on their CAN bus, shared by sim.door_ecus and the
// scenario world: drain the bus without blocking, step the simulator with what came, send what
// it returns.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "activedoor/can/can_bus.h"
#include "activedoor/sim/ecus/door_ecu_simulator.h"

namespace activedoor::sim::ecus {

enum class ExchangeError { kBus, kEncode };

// At most 256 frames are drained per call (the rest waits for the next); error frames are
// skipped. Problems go to `report` with a message naming the interface and the cause; a frame
// that cannot be encoded ends the call before anything is sent. `received` is scratch space
// kept by the caller so the cycle does not allocate.
void ExchangeFrames(can::CanBus& bus, const std::string& interface, DoorEcuSimulator& simulator,
                    std::int64_t now_ns, std::vector<can::Frame>& received,
                    const std::function<void(ExchangeError, std::string)>& report);

}  // namespace activedoor::sim::ecus
