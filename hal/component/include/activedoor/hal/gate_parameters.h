// The parameters of the hal's actuator gate (hal/gate), declared once on the hal component,
// with the code that turns them into the gate's configuration.
#pragma once

#include <cstdint>
#include <string>

#include "activedoor/gate/actuator_gate.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::hal {

class GateParameters {
 public:
  explicit GateParameters(runtime::Component& owner);

  // Errors: an unknown door mode in allowed_modes (names it).
  runtime::Expected<gate::ActuatorGateConfig> Config(int joints) const;
  double command_timeout_ms() const { return command_timeout_ms_; }

 private:
  runtime::Parameter<double> torque_limit_;
  runtime::Parameter<double> rate_limit_;
  runtime::Parameter<double> command_timeout_ms_;
  runtime::Parameter<double> door_mode_timeout_ms_;
  runtime::Parameter<double> command_recovery_time_ms_;
  runtime::Parameter<std::string> allowed_modes_;
};

}  // namespace activedoor::hal
