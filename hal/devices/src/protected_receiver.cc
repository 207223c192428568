#include "activedoor/devices/protected_receiver.h"

#include <span>

namespace activedoor::devices {

const char* ToString(FrameShape shape) {
  switch (shape) {
    case FrameShape::kOk:
      return "ok";
    case FrameShape::kWrongFormat:
      return "wrong frame format";
    case FrameShape::kWrongLength:
      return "wrong length";
  }
  return "?";
}

FrameShape CheckShape(const can::Message& message, const can::Frame& frame) {
  if (frame.fd != message.fd || frame.extended != message.extended) return FrameShape::kWrongFormat;
  if (frame.size != message.size) return FrameShape::kWrongLength;
  return FrameShape::kOk;
}

can::Expected<ProtectedReceiver> ProtectedReceiver::Create(const can::Message& message,
                                                           int timeout_cycles) {
  auto config = can::E2eConfigFor(message, timeout_cycles);
  if (!config) return can::Error{config.message()};
  auto checker = can::E2eChecker::Create(*config);
  if (!checker) return can::Error{checker.message()};
  return ProtectedReceiver(message, *checker);
}

can::Expected<ProtectedReceiver> ProtectedReceiver::CreateWithTimeout(const can::Message& message,
                                                                      std::int64_t timeout_ns) {
  auto config = can::E2eConfigFor(message);
  if (!config) return can::Error{config.message()};
  config->timeout_ns = timeout_ns;
  auto checker = can::E2eChecker::Create(*config);
  if (!checker) return can::Error{message.name + ": " + checker.message()};
  return ProtectedReceiver(message, *checker);
}

can::E2eResult ProtectedReceiver::Check(const can::Frame& frame, std::int64_t now_ns) {
  last_shape_ = CheckShape(*message_, frame);
  if (last_shape_ != FrameShape::kOk) return checker_.RejectMalformed();
  can::E2eResult result =
      checker_.Check(std::span<const std::uint8_t>(frame.data.data(), frame.size), now_ns);
  if (result.released) last_released_ns_ = now_ns;
  return result;
}

std::optional<can::E2eResult> ProtectedReceiver::Poll(std::int64_t now_ns) {
  return checker_.Poll(now_ns);
}

bool ProtectedReceiver::valid(std::int64_t now_ns) const {
  return checker_.state() == can::E2eState::kValid && last_released_ns_ &&
         now_ns - *last_released_ns_ <= checker_.config().timeout_ns;
}

}  // namespace activedoor::devices
