// Little-endian byte writing and bounds-checked reading for the .bwave format.
// Every multi-byte value is assembled byte by byte, so the file layout does not depend
// on the host's endianness or struct padding. The reader never reads past its span and
// reports the first failure with the absolute byte offset and the field's name.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave::asset_format {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::byte>& out) : out_(out) {}

  void u8(uint8_t v) { out_.push_back(std::byte{v}); }
  void u16(uint16_t v) { put_le(v, 2); }
  void u32(uint32_t v) { put_le(v, 4); }
  void u64(uint64_t v) { put_le(v, 8); }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  // LEB128: 7 bits per byte, low bits first, high bit set on all but the last byte.
  void varint(uint64_t v) {
    while (v >= 0x80) {
      u8(static_cast<uint8_t>(v | 0x80));
      v >>= 7;
    }
    u8(static_cast<uint8_t>(v));
  }
  // u32 length, then the bytes (no terminator).
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    out_.insert(out_.end(), p, p + s.size());
  }
  void bytes(std::span<const std::byte> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  // Overwrites 4 bytes at `at` (for fields known only after later data is written).
  void patch_u32(size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) out_[at + i] = std::byte{static_cast<uint8_t>(v >> (8 * i))};
  }
  size_t size() const { return out_.size(); }

 private:
  void put_le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(std::byte{static_cast<uint8_t>(v >> (8 * i))});
  }
  std::vector<std::byte>& out_;
};

// Reads from a span that starts at absolute offset `base` of what `where` names
// ("wave.bwave: section 'META'"). After the first failure every read fails, and status()
// says what and where.
class ByteReader {
 public:
  ByteReader(std::span<const std::byte> bytes, uint64_t base, std::string where)
      : bytes_(bytes), base_(base), where_(std::move(where)) {}

  bool u8(uint8_t& v, const char* field) {
    uint64_t x = 0;
    if (!get_le(x, 1, field)) return false;
    v = static_cast<uint8_t>(x);
    return true;
  }
  bool u16(uint16_t& v, const char* field) {
    uint64_t x = 0;
    if (!get_le(x, 2, field)) return false;
    v = static_cast<uint16_t>(x);
    return true;
  }
  bool u32(uint32_t& v, const char* field) {
    uint64_t x = 0;
    if (!get_le(x, 4, field)) return false;
    v = static_cast<uint32_t>(x);
    return true;
  }
  bool u64(uint64_t& v, const char* field) { return get_le(v, 8, field); }
  bool f32(float& v, const char* field) {
    uint32_t x = 0;
    if (!u32(x, field)) return false;
    v = std::bit_cast<float>(x);
    return true;
  }
  bool f64(double& v, const char* field) {
    uint64_t x = 0;
    if (!u64(x, field)) return false;
    v = std::bit_cast<double>(x);
    return true;
  }
  bool varint(uint64_t& v, const char* field) {
    const uint64_t start = pos_;
    v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      uint8_t b = 0;
      if (!u8(b, field)) return false;
      if (shift == 63 && b > 1)
        return fail_at(start, StatusCode::corrupt_data,
                       std::string("varint '") + field + "' overflows 64 bits");
      v |= static_cast<uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return true;
    }
    return fail_at(start, StatusCode::corrupt_data,
                   std::string("varint '") + field + "' is longer than 10 bytes");
  }
  // A u32-length-prefixed string; the length is checked against what is left first.
  bool str(std::string& s, const char* field) {
    uint32_t n = 0;
    const uint64_t start = pos_;
    if (!u32(n, field)) return false;
    if (n > remaining())
      return fail_at(start, StatusCode::corrupt_data,
                     std::string("string '") + field + "' claims " + std::to_string(n) +
                         " bytes but only " + std::to_string(remaining()) + " are left");
    s.assign(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return true;
  }
  bool take(std::span<const std::byte>& out, uint64_t n, const char* field) {
    if (n > remaining()) return truncated(n, field);
    out = bytes_.subspan(static_cast<size_t>(pos_), static_cast<size_t>(n));
    pos_ += n;
    return true;
  }

  uint64_t remaining() const { return bytes_.size() - pos_; }
  uint64_t position() const { return pos_; }
  uint64_t absolute() const { return base_ + pos_; }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

  // Records a failure found by the caller at the current position (or at `pos`).
  bool fail(StatusCode code, const std::string& what) { return fail_at(pos_, code, what); }
  bool fail_at(uint64_t pos, StatusCode code, const std::string& what) {
    if (status_.ok())
      status_ = Status(code, where_ + " at byte " + std::to_string(base_ + pos) + ": " + what);
    pos_ = bytes_.size();  // later reads fail too
    return false;
  }

 private:
  bool get_le(uint64_t& v, int n, const char* field) {
    if (!status_.ok()) return false;
    if (static_cast<uint64_t>(n) > remaining()) return truncated(static_cast<uint64_t>(n), field);
    v = 0;
    for (int i = 0; i < n; ++i)
      v |= static_cast<uint64_t>(std::to_integer<uint8_t>(bytes_[pos_ + i])) << (8 * i);
    pos_ += static_cast<uint64_t>(n);
    return true;
  }
  bool truncated(uint64_t n, const char* field) {
    if (!status_.ok()) return false;
    return fail(StatusCode::corrupt_data, std::string("truncated: '") + field + "' needs " +
                                              std::to_string(n) + " bytes, " +
                                              std::to_string(remaining()) + " left");
  }

  std::span<const std::byte> bytes_;
  uint64_t base_;
  std::string where_;
  uint64_t pos_ = 0;
  Status status_;
};

// Zigzag maps signed deltas to small unsigned numbers: 0,-1,1,-2 -> 0,1,2,3.
inline uint64_t zigzag(int64_t v) {
  return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63);
}
inline int64_t unzigzag(uint64_t v) {
  return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1);
}

}  // namespace breakwave::asset_format
