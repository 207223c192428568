// CRC-16/CCITT-FALSE against its catalogue check value and a bit-by-bit reference.
#include "activedoor/can/crc16.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace activedoor::can {
namespace {

std::uint16_t BitByBit(const std::vector<std::uint8_t>& data, std::uint16_t crc) {
  for (std::uint8_t b : data) {
    crc ^= static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

TEST(Crc16Test, CheckValueOfTheCatalogue) {
  const std::vector<std::uint8_t> text = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(Crc16CcittFalse(text), 0x29B1);
}

TEST(Crc16Test, TableMatchesTheBitwiseDefinitionAndChains) {
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    std::vector<std::uint8_t> data(static_cast<std::size_t>(n % 70));
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(Crc16CcittFalse(data), BitByBit(data, 0xFFFF)) << n;
    const std::size_t half = data.size() / 2;
    const std::uint16_t first = Crc16CcittFalse({data.data(), half});
    EXPECT_EQ(Crc16CcittFalseRaw({data.data() + half, data.size() - half}, first),
              Crc16CcittFalse(data));
  }
}

}  // namespace
}  // namespace activedoor::can
