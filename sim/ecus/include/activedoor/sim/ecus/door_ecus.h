// sim.door_ecus: the simulated drive ECU (Drive1), sensor node and door lock of a 1-DOF
// swing door on a CAN bus, the counterpart of hal.door_hal. A thin binding of
// DoorEcuSimulator (see there for the model): every millisecond it drains the bus, steps the
// simulator and sends its frames. No topics: the door talks CAN only. Fault scenarios:
// SetSensorNodeFault, or the parameter sensor_node_fault from the start.
//
// Faults: 1 CAN send/receive error, 2 a frame could not be encoded.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/can/can_bus.h"
#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/can_bus_parameters.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/sim/ecus/door_ecu_simulator.h"

namespace activedoor::sim::ecus {

class DoorEcus final : public runtime::Component {
 public:
  explicit DoorEcus(runtime::ComponentContext context);
  ~DoorEcus() override;
  DoorEcus(const DoorEcus&) = delete;
  DoorEcus& operator=(const DoorEcus&) = delete;
  DoorEcus(DoorEcus&&) = delete;
  DoorEcus& operator=(DoorEcus&&) = delete;

  enum FaultCode : std::uint32_t { kFaultBus = 1, kFaultEncode = 2 };

  // The simulator, once configured (tests, diagnostics); nullptr before.
  const DoorEcuSimulator* simulator() const { return simulator_ ? &*simulator_ : nullptr; }
  // The same, to script the peripherals (buttons, ultrasonic distances) in tests.
  DoorEcuSimulator* mutable_simulator() { return simulator_ ? &*simulator_ : nullptr; }
  // Fault scenarios: silence or corrupt the sensor node from the next cycle on. Call it from
  // the thread that runs the lock-step loop (between RunFor calls), after configure.
  void SetSensorNodeFault(SensorNodeFault fault);

 private:
  runtime::Status OnConfigure() override;
  void Cycle();

  hal::CanBusParameters can_bus_{*this};
  runtime::Parameter<std::string> params_dir_{
      *this,
      {.name = "params_dir",
       .default_value = std::string(""),
       .description = "directory of swing_door_bmw3_like.yaml; empty: the source tree's "
                      "sim/params"}};
  runtime::Parameter<double> pitch_{*this,
                                    {.name = "inclination_pitch",
                                     .unit = "rad",
                                     .default_value = 0.0,
                                     .min = -0.5,
                                     .max = 0.5,
                                     .description = "vehicle pitch, > 0 nose down"}};
  runtime::Parameter<double> roll_{*this,
                                   {.name = "inclination_roll",
                                    .unit = "rad",
                                    .default_value = 0.0,
                                    .min = -0.5,
                                    .max = 0.5,
                                    .description = "vehicle roll, > 0 driver's side down"}};
  runtime::Parameter<double> initial_angle_{*this,
                                            {.name = "initial_angle",
                                             .unit = "rad",
                                             .default_value = 0.35,
                                             .min = 0.0,
                                             .max = 1.5,
                                             .description = "door angle at start, at rest"}};
  runtime::Parameter<std::int64_t> seed_{*this,
                                         {.name = "seed",
                                          .default_value = std::int64_t{1},
                                          .min = 0.0,
                                          .description = "seed of the sensor noise"}};

  runtime::Parameter<bool> initially_latched_{
      *this,
      {.name = "initially_latched",
       .default_value = false,
       .description = "start with the door closed in the main latch (initial_angle ignored)"}};
  runtime::Parameter<double> min_latch_speed_{
      *this,
      {.name = "min_latch_speed",
       .unit = "rad/s",
       .default_value = 0.1,
       .min = 0.0,
       .max = 5.0,
       .description = "closing speed below which the lock engages only its pre-latch"}};
  runtime::Parameter<double> max_latch_speed_{
      *this,
      {.name = "max_latch_speed",
       .unit = "rad/s",
       .default_value = 0.6,
       .min = 0.0,
       .max = 5.0,
       .description = "closing speed above which the lock counts a slam"}};
  runtime::Parameter<std::string> sensor_node_fault_{
      *this,
      {.name = "sensor_node_fault",
       .default_value = std::string("none"),
       .description = "sensor node fault from the start: none, silent or bad_crc"}};

  runtime::Timer cycle_{*this, "cycle", std::chrono::milliseconds(1), [this] { Cycle(); }};

  std::unique_ptr<can::CanBus> bus_;
  can::InProcessBus* inproc_ = nullptr;  // set for inproc:<name>: the bus time follows ours
  std::optional<DoorEcuSimulator> simulator_;
  std::vector<can::Frame> received_;
};

}  // namespace activedoor::sim::ecus
