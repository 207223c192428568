// CRC-16 of the AUTOSAR CRC library (Crc_CalculateCRC16), table-driven.
//
//   CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no xor-out;
//   check("123456789") = 0x29B1
//
// Crc16CcittFalseRaw continues the register from `start` (no init), which is how E2E Profile 5
// chains the data bytes and then the data ID into one CRC.
#pragma once

#include <cstdint>
#include <span>

namespace activedoor::can {

std::uint16_t Crc16CcittFalse(std::span<const std::uint8_t> data);
std::uint16_t Crc16CcittFalseRaw(std::span<const std::uint8_t> data, std::uint16_t start);

}  // namespace activedoor::can
