#include "activedoor/can/crc16.h"

#include <array>

namespace activedoor::can {
namespace {

using Table = std::array<std::uint16_t, 256>;

// Appending a zero byte to register state `s`.
constexpr std::uint16_t Zero(const Table& t0, std::uint16_t s) {
  return static_cast<std::uint16_t>((s << 8) ^ t0[s >> 8]);
}

// Slicing by 4: kTables[k][i] is the register after the state (i << 8) took k + 1 zero bytes.
// The CRC is linear, so four bytes b0..b3 fed to state c give
//   T3[x >> 8] ^ T2[x & 0xFF] ^ T1[b2] ^ T0[b3],   x = c ^ (b0 << 8 | b1):
// four independent look-ups instead of a chain of four (the E2E check of every received frame
// is mostly this CRC).
constexpr std::array<Table, 4> MakeTables() {
  std::array<Table, 4> tables{};
  for (int i = 0; i < 256; ++i) {
    auto r = static_cast<std::uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit) {
      r = (r & 0x8000) ? static_cast<std::uint16_t>((r << 1) ^ 0x1021)
                       : static_cast<std::uint16_t>(r << 1);
    }
    tables[0][static_cast<std::size_t>(i)] = r;
  }
  for (std::size_t k = 1; k < 4; ++k) {
    for (std::size_t i = 0; i < 256; ++i) tables[k][i] = Zero(tables[0], tables[k - 1][i]);
  }
  return tables;
}

constexpr auto kTables = MakeTables();

}  // namespace

std::uint16_t Crc16CcittFalseRaw(std::span<const std::uint8_t> data, std::uint16_t start) {
  const Table& t0 = kTables[0];
  const Table& t1 = kTables[1];
  const Table& t2 = kTables[2];
  const Table& t3 = kTables[3];
  std::uint16_t crc = start;
  std::size_t i = 0;
  for (; i + 4 <= data.size(); i += 4) {
    const auto x = static_cast<std::uint16_t>(crc ^ (data[i] << 8 | data[i + 1]));
    crc = static_cast<std::uint16_t>(t3[x >> 8] ^ t2[x & 0xFF] ^ t1[data[i + 2]] ^ t0[data[i + 3]]);
  }
  for (; i < data.size(); ++i) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ t0[((crc >> 8) ^ data[i]) & 0xFF]);
  }
  return crc;
}

std::uint16_t Crc16CcittFalse(std::span<const std::uint8_t> data) {
  return Crc16CcittFalseRaw(data, 0xFFFF);
}

}  // namespace activedoor::can
