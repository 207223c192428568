#include "activedoor/devices/remote_control.h"

#include <cmath>
#include <string>

#include "signal_lookup.h"

namespace activedoor::devices {
namespace {

constexpr const char* kSourceLabels[] = {"None", "RemoteKey", "InteriorButton", "ExteriorButton"};

}  // namespace

const char* ToString(ButtonSource source) {
  const auto i = static_cast<std::size_t>(source);
  return i < std::size(kSourceLabels) ? kSourceLabels[i] : "?";
}

can::Expected<RemoteButtonsCodec> RemoteButtonsCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "RemoteControl_Buttons");
  if (!message) return can::Error{message.message()};
  RemoteButtonsCodec c(**message, *(*message)->e2e_data_id);
  auto s = detail::ResolveSignals(**message, {{"Buttons_AutoOpen", &c.auto_open_},
                                              {"Buttons_AutoClose", &c.auto_close_},
                                              {"Buttons_PushOpen", &c.push_open_},
                                              {"Buttons_PushClose", &c.push_close_},
                                              {"Buttons_Emergency", &c.emergency_},
                                              {"Buttons_Source", &c.source_}});
  if (!s) return can::Error{s.message()};
  if (auto t = detail::CheckValueTable(**message, c.source_, kSourceLabels); !t) {
    return can::Error{t.message()};
  }
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> RemoteButtonsCodec::Encode(const RemoteButtons& b) {
  values_[auto_open_] = b.auto_open ? 1.0 : 0.0;
  values_[auto_close_] = b.auto_close ? 1.0 : 0.0;
  values_[push_open_] = b.push_open ? 1.0 : 0.0;
  values_[push_close_] = b.push_close ? 1.0 : 0.0;
  values_[emergency_] = b.emergency ? 1.0 : 0.0;
  values_[source_] = static_cast<double>(b.source);
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status RemoteButtonsCodec::Decode(const can::Frame& frame, RemoteButtons& out) {
  // can::Decode rejects raw values outside the value table, so the cast is in range.
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.auto_open = v[auto_open_] != 0.0;
  out.auto_close = v[auto_close_] != 0.0;
  out.push_open = v[push_open_] != 0.0;
  out.push_close = v[push_close_] != 0.0;
  out.emergency = v[emergency_] != 0.0;
  out.source = static_cast<ButtonSource>(std::lround(v[source_]));
  return {};
}

}  // namespace activedoor::devices
