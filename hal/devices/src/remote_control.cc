#include "activedoor/devices/remote_control.h"

#include "activedoor/can/door_codec.h"
#include "codec_binding.h"

namespace activedoor::devices {
namespace {

namespace door = can::door;
using Source = door::RemoteControlButtons::Source;

constexpr const char* kSourceLabels[] = {"None", "RemoteKey", "InteriorButton", "ExteriorButton"};

// ButtonSource is the VAL_ table of Buttons_Source in hal/door.dbc, value for value.
static_assert(static_cast<int>(Source::kNone) == static_cast<int>(ButtonSource::kNone) &&
              static_cast<int>(Source::kRemoteKey) == static_cast<int>(ButtonSource::kRemoteKey) &&
              static_cast<int>(Source::kInteriorButton) ==
                  static_cast<int>(ButtonSource::kInteriorButton) &&
              static_cast<int>(Source::kExteriorButton) ==
                  static_cast<int>(ButtonSource::kExteriorButton));

}  // namespace

const char* ToString(ButtonSource source) {
  const auto i = static_cast<std::size_t>(source);
  return i < std::size(kSourceLabels) ? kSourceLabels[i] : "?";
}

can::Expected<RemoteButtonsCodec> RemoteButtonsCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::RemoteControlButtons::layout());
  if (!message) return can::Error{message.message()};
  return RemoteButtonsCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> RemoteButtonsCodec::Encode(const RemoteButtons& b) {
  door::RemoteControlButtons out;
  out.auto_open = b.auto_open;
  out.auto_close = b.auto_close;
  out.push_open = b.push_open;
  out.push_close = b.push_close;
  out.emergency = b.emergency;
  out.source = static_cast<Source>(b.source);
  return detail::PackProtected(*message_, out, protector_);
}

can::Status RemoteButtonsCodec::Decode(const can::Frame& frame, RemoteButtons& out) {
  // Unpack rejects raw values outside the value table, so the cast is in range.
  door::RemoteControlButtons in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  out.auto_open = in.auto_open;
  out.auto_close = in.auto_close;
  out.push_open = in.push_open;
  out.push_close = in.push_close;
  out.emergency = in.emergency;
  out.source = static_cast<ButtonSource>(in.source);
  return {};
}

}  // namespace activedoor::devices
