// CRC-32 for section and header checksums. A CRC-32 catches every single-bit and every
// burst error up to 32 bits, which is what the bit-flip test asserts.
#include <array>

#include "asset_format.hpp"

namespace breakwave::asset_format {

namespace {

// Slice-by-4 tables for the reflected polynomial 0xEDB88320, computed at compile time.
constexpr std::array<std::array<uint32_t, 256>, 4> make_tables() {
  std::array<std::array<uint32_t, 256>, 4> t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256; ++i)
    for (int s = 1; s < 4; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xff];
  return t;
}
constexpr auto kTables = make_tables();

}  // namespace

uint32_t crc32(std::span<const std::byte> bytes, uint32_t crc) {
  uint32_t c = ~crc;
  size_t i = 0;
  const size_t n = bytes.size();
  for (; i + 4 <= n; i += 4) {
    c ^= uint32_t(std::to_integer<uint8_t>(bytes[i])) |
         uint32_t(std::to_integer<uint8_t>(bytes[i + 1])) << 8 |
         uint32_t(std::to_integer<uint8_t>(bytes[i + 2])) << 16 |
         uint32_t(std::to_integer<uint8_t>(bytes[i + 3])) << 24;
    c = kTables[3][c & 0xff] ^ kTables[2][(c >> 8) & 0xff] ^ kTables[1][(c >> 16) & 0xff] ^
        kTables[0][c >> 24];
  }
  for (; i < n; ++i) c = kTables[0][(c ^ std::to_integer<uint8_t>(bytes[i])) & 0xff] ^ (c >> 8);
  return ~c;
}

}  // namespace breakwave::asset_format
