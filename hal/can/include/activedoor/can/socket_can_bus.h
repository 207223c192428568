// CanBus over a SocketCAN socket.
#pragma once

#include <optional>
#include <string_view>

#include "activedoor/can/can_bus.h"
#include "activedoor/can/can_socket.h"

namespace activedoor::can {

class SocketCanBus final : public CanBus {
 public:
  explicit SocketCanBus(CanSocket socket) : socket_(std::move(socket)) {}

  static Expected<SocketCanBus> Open(std::string_view interface, const SocketOptions& options = {});

  Expected<SendOutcome> Send(const Frame& frame) override { return socket_.Send(frame); }
  Expected<std::optional<ReceivedFrame>> Receive() override { return socket_.Receive(); }
  // rtnetlink restart of the socket's interface (controller_restart.h).
  Status RestartController() override;

  CanSocket& socket() { return socket_; }

 private:
  CanSocket socket_;
};

}  // namespace activedoor::can
