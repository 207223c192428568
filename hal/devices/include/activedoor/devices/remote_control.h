// The remote control receiver and the door's buttons (RemoteControl_Buttons, every 20 ms,
// E2E-protected): which request is pressed (thesis 5.2.3.1: AO, AC, APO, APC, EMERGENCY) and
// from which device. The codec checks the Buttons_Source value table on Create.
#pragma once

#include <cstddef>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

// VAL_ Buttons_Source, in raw-value order.
enum class ButtonSource { kNone, kRemoteKey, kInteriorButton, kExteriorButton };
const char* ToString(ButtonSource source);

// 1 while pressed.
struct RemoteButtons {
  bool auto_open = false;   // AO
  bool auto_close = false;  // AC
  bool push_open = false;   // APO
  bool push_close = false;  // APC
  bool emergency = false;   // EMERGENCY
  ButtonSource source = ButtonSource::kNone;
  bool operator==(const RemoteButtons&) const = default;
};

// Codec of RemoteControl_Buttons. `db` must outlive it.
class RemoteButtonsCodec {
 public:
  static can::Expected<RemoteButtonsCodec> Create(const can::Database& db);
  can::Expected<can::Frame> Encode(const RemoteButtons& buttons);  // protected
  can::Status Decode(const can::Frame& frame, RemoteButtons& out);
  const can::Message& message() const { return *message_; }

 private:
  RemoteButtonsCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

}  // namespace activedoor::devices
