#include "activedoor/sim/ecus/door_ecus.h"

#include <string_view>
#include <utility>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/sim/ecus/bus_exchange.h"
#include "activedoor/sim/swing_door_params.h"

namespace activedoor::sim::ecus {
namespace {

constexpr std::string_view kDoorParamsFile = "swing_door_bmw3_like.yaml";

}  // namespace

DoorEcus::DoorEcus(runtime::ComponentContext context) : Component(std::move(context)) {}
DoorEcus::~DoorEcus() = default;

runtime::Status DoorEcus::OnConfigure() {
  simulator_.reset();
  bus_.reset();
  inproc_ = nullptr;

  auto db = can_bus_.LoadDatabase();
  if (!db) return db.status();

  const std::string dir = params_dir_.value().empty() ? std::string(ACTIVEDOOR_DEFAULT_PARAMS_DIR)
                                                      : params_dir_.value();
  auto door = LoadSwingDoorParams(dir + "/" + std::string(kDoorParamsFile));
  if (!door) return runtime::Error{"parameter params_dir: " + door.message()};

  const auto sensor_fault = ParseSensorNodeFault(sensor_node_fault_.value());
  if (!sensor_fault) {
    return runtime::Error{"parameter sensor_node_fault: '" + sensor_node_fault_.value() +
                          "' is none of none, silent, bad_crc"};
  }

  DoorEcuConfig config;
  config.door = std::move(*door);
  config.inclination = {.pitch = pitch_.value(), .roll = roll_.value()};
  config.initial_angle = initial_angle_;
  config.initially_latched = initially_latched_;
  config.lock.min_latch_speed = min_latch_speed_;
  config.lock.max_latch_speed = max_latch_speed_;
  config.seed = static_cast<std::uint64_t>(seed_.value());
  auto simulator = DoorEcuSimulator::Create(std::move(*db), config);
  if (!simulator) return runtime::Error{simulator.message()};
  simulator_.emplace(std::move(*simulator));
  simulator_->SetSensorNodeFault(*sensor_fault);

  auto bus = can_bus_.OpenBus(&inproc_);
  if (!bus) return bus.status();
  bus_ = std::move(*bus);
  return {};
}

void DoorEcus::SetSensorNodeFault(SensorNodeFault fault) {
  if (simulator_) simulator_->SetSensorNodeFault(fault);
}

void DoorEcus::Cycle() {
  const std::int64_t now = Now().count();
  if (inproc_ != nullptr) inproc_->set_now(now);

  ExchangeFrames(*bus_, can_bus_.interface(), *simulator_, now, received_,
                 [this](ExchangeError e, std::string message) {
                   ReportFault(e == ExchangeError::kBus ? kFaultBus : kFaultEncode,
                               std::move(message));
                 });
}

}  // namespace activedoor::sim::ecus
