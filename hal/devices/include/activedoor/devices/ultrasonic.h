// The door's ultrasonic obstacle sensor array (Ultrasonic_Distance, every 20 ms, E2E-protected,
// Motorola byte order): four echo distances along the door's lower edge (channel 1 near the
// hinge, 4 at the door tip) and the array's health. The codec checks the Ultrasonic_Status
// value table on Create.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

// VAL_ Ultrasonic_Status, in raw-value order.
enum class UltrasonicStatus {
  kOk,        // 0 "Ok": every channel measures
  kBlind,     // 1 "Blind": transducers covered (dirt, ice, snow): no echo can be trusted
  kDegraded,  // 2 "Degraded": measures with reduced range or accuracy (rain, cross-talk)
  kFault,     // 3 "Fault": internal error; the distances mean nothing
};
const char* ToString(UltrasonicStatus status);
// Ok and Degraded: the distances may be used.
inline bool Usable(UltrasonicStatus s) {
  return s == UltrasonicStatus::kOk || s == UltrasonicStatus::kDegraded;
}

inline constexpr std::size_t kUltrasonicChannels = 4;
inline constexpr double kUltrasonicNoEcho = 4.095;  // [m] raw 4095: no echo in range
inline constexpr double kUltrasonicMaxRange = 4.0;  // [m] echoes beyond this are not reported

struct UltrasonicDistances {
  // [m] per channel (index 0 = channel 1, near the hinge); nullopt = no echo in range.
  std::array<std::optional<double>, kUltrasonicChannels> distance{};
  UltrasonicStatus status = UltrasonicStatus::kOk;
  bool operator==(const UltrasonicDistances&) const = default;
};

// Codec of Ultrasonic_Distance. `db` must outlive it. Encode sends nullopt as 4.095 and clamps
// a distance to [0, 4.094] m; Decode reads 4.095 (raw 4095) as nullopt.
class UltrasonicCodec {
 public:
  // Errors: message or signal missing, not E2E-protected, a status value table that differs.
  static can::Expected<UltrasonicCodec> Create(const can::Database& db);
  can::Expected<can::Frame> Encode(const UltrasonicDistances& distances);  // protected
  can::Status Decode(const can::Frame& frame, UltrasonicDistances& out);
  const can::Message& message() const { return *message_; }

 private:
  UltrasonicCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

}  // namespace activedoor::devices
