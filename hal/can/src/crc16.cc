#include "activedoor/can/crc16.h"

#include <array>

namespace activedoor::can {
namespace {

constexpr std::array<std::uint16_t, 256> MakeTable() {
  std::array<std::uint16_t, 256> table{};
  for (int i = 0; i < 256; ++i) {
    auto r = static_cast<std::uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit) {
      r = (r & 0x8000) ? static_cast<std::uint16_t>((r << 1) ^ 0x1021)
                       : static_cast<std::uint16_t>(r << 1);
    }
    table[static_cast<std::size_t>(i)] = r;
  }
  return table;
}

constexpr auto kTable = MakeTable();

}  // namespace

std::uint16_t Crc16CcittFalseRaw(std::span<const std::uint8_t> data, std::uint16_t start) {
  std::uint16_t crc = start;
  for (std::uint8_t byte : data) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[((crc >> 8) ^ byte) & 0xFF]);
  }
  return crc;
}

std::uint16_t Crc16CcittFalse(std::span<const std::uint8_t> data) {
  return Crc16CcittFalseRaw(data, 0xFFFF);
}

}  // namespace activedoor::can
