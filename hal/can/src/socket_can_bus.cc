#include "activedoor/can/socket_can_bus.h"

#include "activedoor/can/controller_restart.h"

namespace activedoor::can {

Expected<SocketCanBus> SocketCanBus::Open(std::string_view interface,
                                          const SocketOptions& options) {
  Expected<CanSocket> socket = CanSocket::Open(interface, options);
  if (!socket) return Error{socket.message()};
  return SocketCanBus(std::move(socket.value()));
}

Status SocketCanBus::RestartController() { return can::RestartController(socket_.interface()); }

}  // namespace activedoor::can
