// Sender side of the door's E2E protection, in the manner of AUTOSAR E2E Profile 1
// (variant 1A, DataIDMode BOTH):
//
//   byte 0          CRC-8 (SAE J1850 polynomial 0x1D, start 0x00, no final XOR) over
//                   DataID low byte, DataID high byte, then bytes 1..n-1 of the frame
//   byte 1 bits 0-3 alive counter 0..14, +1 per frame, wrapping 14 -> 0 (15 is invalid)
//   bytes 1..n-1    the rest is application data, all of it covered by the CRC
//
// The 16-bit data ID is never transmitted: a frame from another sender or of another
// message (masquerade) fails the CRC. In the DBC, protected messages carry the attribute
// E2EDataId and the signals <Prefix>_Crc (0|8) and <Prefix>_Counter (8|4).
#pragma once

#include <cstdint>
#include <span>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

inline constexpr std::uint8_t kE2eCounterModulo = 15;  // counter values 0..14
inline constexpr std::uint8_t kE2eMinSize = 2;         // CRC byte + counter byte

// The CRC as defined above, over `payload` (byte 0 is skipped).
std::uint8_t E2eCrc(std::uint16_t data_id, std::span<const std::uint8_t> payload);

// The counter nibble of a protected payload.
inline std::uint8_t E2eCounter(std::span<const std::uint8_t> payload) {
  return static_cast<std::uint8_t>(payload[1] & 0x0F);
}

// Ok if `message` is E2E-protected and its first signals lie where the profile puts
// CRC and counter; otherwise an error naming the message and file:line.
Status ValidateE2eLayout(const Message& message);

// Recomputes the CRC of a protected frame of `message` in place, keeping its counter: for fault
// injection that alters a frame after it was protected (a sender bug, not a bus error).
Status E2eRefreshCrc(const Message& message, Frame& frame);

class E2eProtector {
 public:
  explicit E2eProtector(std::uint16_t data_id, std::uint8_t first_counter = 0);

  // Writes counter and CRC into an encoded frame (size >= 2) and advances the counter.
  Status Protect(Frame& frame);

  std::uint16_t data_id() const { return data_id_; }
  std::uint8_t next_counter() const { return counter_; }

 private:
  std::uint16_t data_id_;
  std::uint8_t counter_;
};

}  // namespace activedoor::can
