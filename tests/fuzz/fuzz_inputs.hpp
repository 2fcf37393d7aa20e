// Inputs the fuzz targets derive from libFuzzer's bytes: the file with its size and CRC-32s
// repaired (so that mutations get past the checksums into the section decoders), and bytes
// wrapped as the decompressed contents of one frame chunk of an otherwise valid asset (so
// that mutations reach the chunk decoder past zstd, and decode to assets that validate).
#pragma once

#include <zstd.h>

#include <cstdint>
#include <vector>

#include "asset_bytes.hpp"
#include "asset_format.hpp"
#include "breakwave/asset.hpp"

namespace breakwave::fuzz {

namespace af = breakwave::asset_format;

inline uint64_t get_le(const std::vector<std::byte>& b, size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= uint64_t(std::to_integer<uint8_t>(b[at + i])) << (8 * i);
  return v;
}
inline void put_le(std::vector<std::byte>& b, size_t at, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b[at + i] = std::byte(uint8_t(v >> (8 * i)));
}

inline void repair(std::vector<std::byte>& f) {
  if (f.size() < af::kHeaderSize) return;
  put_le(f, 24, f.size(), 8);
  const uint64_t header = get_le(f, 16, 4), count = get_le(f, 20, 4);
  if (header < af::kHeaderSize || header > af::kMaxHeaderSize || count > af::kMaxSections) return;
  const uint64_t table_end = header + count * af::kSectionEntrySize;
  if (table_end > f.size()) return;
  for (uint64_t e = header; e < table_end; e += af::kSectionEntrySize) {
    const uint64_t off = get_le(f, e + 8, 8), size = get_le(f, e + 16, 8);
    if (off <= f.size() && size <= f.size() - off)
      put_le(f, e + 24, af::crc32(std::span(f).subspan(off, size)), 4);
  }
  uint32_t crc = af::crc32(std::span(f).subspan(0, af::kHeaderChecksumAt));
  crc = af::crc32(std::span(f).subspan(af::kHeaderSize, table_end - af::kHeaderSize), crc);
  put_le(f, af::kHeaderChecksumAt, crc, 4);
}

inline std::vector<std::byte> wrap_chunk(const uint8_t* payload, size_t size, uint32_t frames) {
  breakwave::AssetMetadata meta;
  meta.particle_spacing = 0.01;
  meta.frame_interval = 1.0 / 30;
  meta.loop_end = frames;      // the stored frames span the loop
  meta.domain_min = {-1, -2};  // the quantization origin; margin 3 m
  meta.domain_max = {2, 1};
  std::vector<std::byte> z(ZSTD_compressBound(size));
  const size_t zn = ZSTD_compress(z.data(), z.size(), payload, size, 1);
  if (ZSTD_isError(zn)) return {};
  z.resize(zn);
  std::vector<std::byte> index;
  af::ByteWriter w(index);
  w.u64(frames);
  w.u32(af::kFramesPerChunk);
  w.u32(1);
  w.f64(-1.0);
  w.f64(-2.0);
  w.f64(0.001);
  w.f64(af::kDensityStep);
  w.f64(af::kVelocityStep);
  w.u32(frames);
  w.u64(0);
  w.u64(zn);
  w.u64(size);
  const af::SectionBlob sections[] = {
      {af::kKindMetadata, af::kSectionRequired, af::encode_metadata(meta)},
      {af::kKindGround, af::kSectionRequired, af::encode_ground({})},
      {af::kKindFrameIndex, af::kSectionRequired, index},
      {af::kKindFrameData, af::kSectionRequired, z},
  };
  return af::encode_container(sections);
}

}  // namespace breakwave::fuzz
