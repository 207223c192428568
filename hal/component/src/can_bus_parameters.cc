#include "activedoor/hal/can_bus_parameters.h"

#include "activedoor/can/dbc_parser.h"
#include "activedoor/hal/in_process_buses.h"

namespace activedoor::hal {

CanBusParameters::CanBusParameters(runtime::Component& owner)
    : can_interface_(owner, {.name = "can_interface",
                             .default_value = std::string("vcan0"),
                             .description = "SocketCAN interface (e.g. vcan0) or inproc:<name> "
                                            "for a registered in-process bus"}),
      dbc_path_(owner, {.name = "dbc_path",
                        .default_value = std::string(""),
                        .description = "signal database; empty: the source tree's hal/door.dbc"}) {}

runtime::Expected<can::Database> CanBusParameters::LoadDatabase() const {
  const std::string path =
      dbc_path_.value().empty() ? std::string(ACTIVEDOOR_DEFAULT_DBC) : dbc_path_.value();
  // Strict: the codecs and the gate trust the database, so what `can check` warns of is an error.
  auto db = can::LoadDbc(path, {.strict = true});
  if (!db) return runtime::Error{"parameter dbc_path: " + db.message()};
  return std::move(*db);
}

runtime::Expected<std::unique_ptr<can::CanBus>> CanBusParameters::OpenBus(
    can::InProcessBus** inproc) const {
  return OpenCanInterface(can_interface_.value(), inproc);
}

}  // namespace activedoor::hal
