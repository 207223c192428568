// Sender side of the door's E2E protection, two AUTOSAR E2E profiles; a message picks one with
// its DBC attribute E2EProfile ("P01" / "P05"; a message without it is P01).
//
// Profile 5 (every CAN FD frame of door.dbc; E2E_P05 with Offset 0):
//   bytes 0..1      CRC-16/CCITT-FALSE (poly 0x1021, start 0xFFFF, no final XOR), low byte
//                   first, over bytes 2..n-1 of the frame, then DataID low byte, DataID high byte
//   byte 2          counter 0..255, +1 per frame, wrapping 255 -> 0
//   bytes 3..n-1    application data, all of it covered by the CRC
//   DBC signals: <Prefix>_Crc 0|16@1+ and <Prefix>_Counter 16|8@1+.
// Profile 1 (classic 8-byte frames; E2E_P01 variant 1A, DataIDMode BOTH):
//   byte 0          CRC-8 SAE J1850 (poly 0x1D, start 0x00, no final XOR) over DataID low byte,
//                   DataID high byte, then bytes 1..n-1 of the frame
//   byte 1 bits 0-3 alive counter 0..14, wrapping 14 -> 0 (15 is invalid)
//   DBC signals: <Prefix>_Crc 0|8@1+ and <Prefix>_Counter 8|4@1+.
// In both, the 16-bit data ID (attribute E2EDataId) is never transmitted: a frame from another
// sender or of another message (masquerade) fails the CRC. Why CRC-16 on the FD frames: a CRC-8
// over 8..16 bytes lets about 0.4 % of 3-bit errors through, CRC-16 none (Hamming distance 4 up
// to 32751 bits); the measured residual error rates are in doc/can-bus-load.md.
#pragma once

#include <cstdint>
#include <span>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

enum class E2eProfile { kP01, kP05 };

const char* ToString(E2eProfile profile);

// Bytes of the header (CRC and counter) at the start of the frame: 2 (P01), 3 (P05).
std::uint8_t E2eHeaderSize(E2eProfile profile);
// Number of counter values: 15 (P01: 0..14), 256 (P05).
std::uint16_t E2eCounterModulo(E2eProfile profile);

// The CRC as the profile defines it over a frame's `payload` (its own CRC bytes are skipped).
// `payload` must hold at least the header.
std::uint16_t E2eComputeCrc(E2eProfile profile, std::uint16_t data_id,
                            std::span<const std::uint8_t> payload);
// The CRC and the counter as transmitted in `payload`.
std::uint16_t E2eReadCrc(E2eProfile profile, std::span<const std::uint8_t> payload);
std::uint8_t E2eReadCounter(E2eProfile profile, std::span<const std::uint8_t> payload);

// The profile `message` declares (attribute E2EProfile; none: P01). Errors name the message,
// file:line and the value.
Expected<E2eProfile> E2eProfileOf(const Message& message);

// Profile 1 only (kept for the classic-frame tools and tests): CRC-8, the counter nibble.
inline constexpr std::uint8_t kE2eCounterModulo = 15;  // P01 counter values 0..14
inline constexpr std::uint8_t kE2eMinSize = 2;         // P01: CRC byte + counter byte
std::uint8_t E2eCrc(std::uint16_t data_id, std::span<const std::uint8_t> payload);
inline std::uint8_t E2eCounter(std::span<const std::uint8_t> payload) {
  return static_cast<std::uint8_t>(payload[1] & 0x0F);
}

class E2eProtector;
// A protector for `message` with `data_id`, in the profile the message declares. Call
// ValidateE2eLayout first: a message whose E2EProfile is unknown gets P01 here.
E2eProtector E2eProtectorFor(const Message& message, std::uint16_t data_id);

// Ok if `message` is E2E-protected and its first signals lie where its profile puts CRC and
// counter; otherwise an error naming the message and file:line.
Status ValidateE2eLayout(const Message& message);

// Recomputes the CRC of a protected frame of `message` in place, keeping its counter: for fault
// injection that alters a frame after it was protected (a sender bug, not a bus error).
Status E2eRefreshCrc(const Message& message, Frame& frame);

class E2eProtector {
 public:
  E2eProtector(E2eProfile profile, std::uint16_t data_id, std::uint8_t first_counter = 0);
  // Profile 1.
  explicit E2eProtector(std::uint16_t data_id, std::uint8_t first_counter = 0)
      : E2eProtector(E2eProfile::kP01, data_id, first_counter) {}

  // Writes counter and CRC into an encoded frame (at least the header long) and advances the
  // counter.
  Status Protect(Frame& frame);

  E2eProfile profile() const { return profile_; }
  std::uint16_t data_id() const { return data_id_; }
  std::uint8_t next_counter() const { return counter_; }

 private:
  E2eProfile profile_;
  std::uint16_t data_id_;
  std::uint8_t counter_;
};

}  // namespace activedoor::can
