// The .bwave version 2 layout: constants, the container (header + section table), and the
// section codecs. docs/asset-format.md is the specification; keep the two in step.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/status.hpp"

namespace breakwave::asset_format {

// PNG-style magic: a high byte catches 7-bit transfers, CR LF / LF catch newline mangling.
inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'B', 'W', 'V', '\r', '\n', 0x1A, '\n'};
inline constexpr uint16_t kVersionMajor = 2;  // 2: splash velocity, still-water level
inline constexpr uint16_t kVersionMinor = 0;
// Written little-endian it reads 04 03 02 01; a byte-swapped writer would be caught.
inline constexpr uint32_t kEndianMarker = 0x01020304;
inline constexpr uint32_t kHeaderSize = 40;        // fixed header since version 1.0
inline constexpr uint32_t kMaxHeaderSize = 4096;   // later minors may grow the header
inline constexpr uint32_t kHeaderChecksumAt = 36;  // offset of the header CRC-32
inline constexpr uint32_t kSectionEntrySize = 32;
inline constexpr uint32_t kMaxSections = 1024;

inline constexpr uint32_t kSectionRequired = 1;  // entry flag: a reader must understand it

// Section kinds are four ASCII characters, stored as a little-endian u32.
constexpr uint32_t fourcc(const char (&s)[5]) {
  return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
         uint32_t(uint8_t(s[3])) << 24;
}
inline constexpr uint32_t kKindMetadata = fourcc("META");
inline constexpr uint32_t kKindGround = fourcc("GRND");
inline constexpr uint32_t kKindFrameIndex = fourcc("FIDX");
inline constexpr uint32_t kKindFrameData = fourcc("FDAT");

// Frame-data limits: what a reader accepts before it allocates anything.
inline constexpr uint32_t kFramesPerChunk = 32;
inline constexpr uint32_t kMaxFramesPerChunk = 1024;
inline constexpr uint64_t kMaxFrames = uint64_t(1) << 20;
inline constexpr uint64_t kMaxChunkRawBytes = uint64_t(16) << 20;   // one decompressed chunk
inline constexpr uint64_t kMaxTotalRawBytes = uint64_t(256) << 20;  // all chunks together
inline constexpr int kZstdLevel = 19;  // fixed, so the same input gives the same bytes
// Quantized coordinates are integers in [0, kMaxUnits] steps of `step` from `origin`.
inline constexpr int64_t kMaxUnits = int64_t(1) << 30;
inline constexpr double kStepsPerSpacing = 128;      // step = l0 / 128: error <= l0 / 256
inline constexpr double kDensityStep = 1.0 / 1024;   // n/n0 error <= 4.9e-4
inline constexpr double kVelocityStep = 1.0 / 1024;  // [m/s]; vx, vy error <= 0.49 mm/s
// The smallest encodings: a vertex is two 1-byte varints, a splash particle six (id and
// five quantities). The reader bounds counts with these before it allocates.
inline constexpr uint64_t kMinVertexBytes = 2;
inline constexpr uint64_t kMinSplashBytes = 6;

std::string kind_name(uint32_t kind);  // "META", or "0x00ab12cd" when not printable
std::string number_text(double v);     // "%.9g": for numbers in error messages

// --- container -----------------------------------------------------------------------

struct Section {
  uint32_t kind = 0;
  uint32_t flags = 0;
  uint64_t offset = 0;  // absolute, in the file
  std::span<const std::byte> bytes;
};

struct Container {
  uint16_t major = 0, minor = 0;
  uint32_t header_size = 0;
  std::vector<Section> sections;  // in table order
};

struct SectionBlob {
  uint32_t kind = 0;
  uint32_t flags = 0;
  std::vector<std::byte> bytes;
};

// Header + table + sections laid out back to back, with checksums filled in.
std::vector<std::byte> encode_container(std::span<const SectionBlob> sections);
// Checks magic, version, endianness, sizes, every entry's bounds, overlaps and checksums.
// The sections' spans point into `file`.
Result<Container> parse_container(std::span<const std::byte> file, const std::string& name);

// --- section codecs ------------------------------------------------------------------

std::vector<std::byte> encode_metadata(const AssetMetadata& meta);
Status decode_metadata(const Section& s, uint16_t minor, const std::string& name,
                       AssetMetadata& out);

std::vector<std::byte> encode_ground(std::span<const Vec2f> profile);
Status decode_ground(const Section& s, const std::string& name, std::vector<Vec2f>& out);

// How frame data is quantized: x = origin_x + units * step (y alike), n/n0 = units *
// density_step, vx = units * velocity_step (vy alike).
struct Quantizer {
  double origin_x = 0, origin_y = 0;
  double step = 1;
  double density_step = kDensityStep;
  double velocity_step = kVelocityStep;
};
Quantizer choose_quantizer(const AssetData& data);

int64_t to_units(float v, double origin, double step);  // nearest, clamped to +-kMaxUnits
float from_units(int64_t u, double origin, double step);

// One chunk of frames <-> its bytes before zstd (asset_chunk_codec.cpp).
Result<std::vector<std::byte>> encode_chunk(std::span<const AssetFrame> frames, const Quantizer& q);
struct ChunkScratch {  // reused from chunk to chunk while decoding
  std::vector<size_t> frame_start;
  std::vector<uint32_t> ids;
  std::vector<int64_t> ref, value;
};
// Fills `out` (one entry per frame of the chunk). `where` names the chunk in errors.
Status decode_chunk(std::span<const std::byte> raw, const std::string& where, const Quantizer& q,
                    ChunkScratch& scratch, std::span<AssetFrame> out);

struct FrameSections {
  std::vector<std::byte> index;  // FIDX
  std::vector<std::byte> data;   // FDAT
};
Result<FrameSections> encode_frames(const AssetData& data);

// What the frame index says, for tools.
struct FrameIndexInfo {
  uint64_t frame_count = 0;
  uint32_t frames_per_chunk = 0;
  uint32_t chunk_count = 0;
  Quantizer quantizer;
  uint64_t raw_bytes = 0;     // decompressed chunk bytes, all chunks
  uint64_t stored_bytes = 0;  // compressed chunk bytes, all chunks
};
Result<FrameIndexInfo> read_frame_index(const Section& index, const Section& data,
                                        const std::string& name);
Status decode_frames(const Section& index, const Section& data, const std::string& name,
                     std::vector<AssetFrame>& out);

// --- checksum ------------------------------------------------------------------------

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32). `crc` continues a previous value.
uint32_t crc32(std::span<const std::byte> bytes, uint32_t crc = 0);

}  // namespace breakwave::asset_format
