// Damaged and hostile inputs: each gives its specific error, none crashes (these tests run
// under AddressSanitizer + UBSan in CI, which turns any out-of-bounds read into a failure).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "asset_format.hpp"
#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

namespace af = asset_format;

std::vector<std::byte> small_bytes() {
  Result<std::vector<std::byte>> b = encode_asset(test::make_small_asset());
  EXPECT_TRUE(b.ok()) << b.status().message();
  return b.ok() ? b.value() : std::vector<std::byte>{};
}

Status load(std::span<const std::byte> bytes) {
  return Asset::load_memory(bytes, "test.bwave").status();
}

bool contains(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

// The sections of a valid file, as blobs that can be edited and re-encoded (with fresh
// checksums) to build files that are well-formed except for one deliberate fault.
std::vector<af::SectionBlob> sections_of(std::span<const std::byte> file) {
  Result<af::Container> c = af::parse_container(file, "test");
  EXPECT_TRUE(c.ok()) << c.status().message();
  std::vector<af::SectionBlob> out;
  if (!c) return out;
  for (const af::Section& s : c->sections)
    out.push_back({s.kind, s.flags, std::vector<std::byte>(s.bytes.begin(), s.bytes.end())});
  return out;
}

af::SectionBlob* find(std::vector<af::SectionBlob>& blobs, uint32_t kind) {
  for (af::SectionBlob& b : blobs)
    if (b.kind == kind) return &b;
  return nullptr;
}

// FIDX: frame count, frames per chunk, chunk count, five doubles; then the chunk entries.
constexpr size_t kIndexHeader = 8 + 4 + 4 + 5 * 8;

void put_u64(std::vector<std::byte>& b, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = std::byte(uint8_t(v >> (8 * i)));
}

TEST(AssetCorruption, SmallAssetIsSmallAndValid) {
  const std::vector<std::byte> bytes = small_bytes();
  EXPECT_LT(bytes.size(), 4096u);  // keeps the per-byte / per-bit loops below fast
  EXPECT_TRUE(load(bytes).ok()) << load(bytes).message();
  Result<af::Container> c = af::parse_container(bytes, "t");
  ASSERT_TRUE(c.ok());
  Result<AssetFileLayout> layout = describe_asset_file(bytes);
  ASSERT_TRUE(layout.ok());
  EXPECT_EQ(layout->chunk_count, 2u);  // the loops below cover more than one chunk
}

TEST(AssetCorruption, EveryTruncationIsAnError) {
  const std::vector<std::byte> bytes = small_bytes();
  for (size_t n = 0; n < bytes.size(); ++n) {
    // A copy of exactly n bytes, so ASan sees any read past the end.
    const std::vector<std::byte> cut(bytes.begin(), bytes.begin() + ptrdiff_t(n));
    const Status s = load(cut);
    ASSERT_FALSE(s.ok()) << "truncated to " << n << " bytes loaded";
    ASSERT_EQ(s.code(), StatusCode::corrupt_data) << n << ": " << s.message();
    ASSERT_TRUE(contains(s.message(), "test.bwave")) << s.message();
  }
}

TEST(AssetCorruption, EverySingleBitFlipIsAnError) {
  // Every byte is covered by the magic, the major version or a CRC-32 (header + table, or
  // its section), and CRC-32 detects every single-bit error, so no flip may load.
  const std::vector<std::byte> bytes = small_bytes();
  std::vector<std::byte> copy = bytes;
  for (size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      copy[i] = bytes[i] ^ std::byte(uint8_t(1u << bit));
      const Status s = load(copy);
      copy[i] = bytes[i];
      ASSERT_FALSE(s.ok()) << "flip of bit " << bit << " of byte " << i << " loaded";
      const StatusCode want = (i == 8 || i == 9) ? StatusCode::unsupported  // major version
                                                 : StatusCode::corrupt_data;
      ASSERT_EQ(s.code(), want) << "byte " << i << " bit " << bit << ": " << s.message();
    }
}

TEST(AssetCorruption, EveryBitFlipBehindRepairedChecksumsIsHandled) {
  // With the CRCs recomputed, flips reach the section decoders: each must give a clean
  // corrupt_data, or load (a flip inside a string or a float may be harmless) - and never
  // read out of bounds (ASan) or hit undefined behaviour (UBSan). Deep inside a zstd
  // frame nearly every flip ends at zstd's own checksum, so FDAT is flipped only over its
  // first 256 bytes (the first chunk's frame header and first blocks); the fuzzer goes
  // further.
  const std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  size_t loaded = 0, refused = 0;
  for (size_t b = 0; b < blobs.size(); ++b)
    for (size_t i = 0;
         i < blobs[b].bytes.size() && (blobs[b].kind != af::kKindFrameData || i < 256); ++i)
      for (int bit = 0; bit < 8; ++bit) {
        std::vector<af::SectionBlob> copy = blobs;
        copy[b].bytes[i] ^= std::byte(uint8_t(1u << bit));
        const Status s = load(af::encode_container(copy));
        ASSERT_TRUE(s.ok() || s.code() == StatusCode::corrupt_data)
            << af::kind_name(blobs[b].kind) << " byte " << i << " bit " << bit << ": "
            << s.message();
        ++(s.ok() ? loaded : refused);
      }
  // The zstd content checksums and the strict layout refuse most flips in the frame data.
  EXPECT_GT(refused, loaded);
  std::printf("repaired-checksum flips: %zu loaded, %zu refused\n", loaded, refused);
}

TEST(AssetCorruption, EmptyFile) {
  const Status s = load({});
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "empty")) << s.message();
}

TEST(AssetCorruption, WrongMagic) {
  std::vector<std::byte> bytes = small_bytes();
  bytes[1] = std::byte('X');
  const Status s = load(bytes);
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "bad magic")) << s.message();
  const std::string text = "[scene]\nname = \"beach\"\n";
  const Status t = load(std::as_bytes(std::span(text)));
  EXPECT_TRUE(contains(t.message(), "bad magic")) << t.message();
}

TEST(AssetCorruption, FutureMajorVersionIsUnsupported) {
  std::vector<std::byte> bytes = small_bytes();
  bytes[8] = std::byte(3);  // major 3; deliberately without fixing the checksum
  const Status s = load(bytes);
  EXPECT_EQ(s.code(), StatusCode::unsupported);
  EXPECT_TRUE(contains(s.message(), "version 3.0")) << s.message();
}

TEST(AssetCorruption, NewerMinorVersionStillLoads) {
  std::vector<std::byte> bytes = small_bytes();
  bytes[10] = std::byte(3);  // 2.3: same layout, maybe more optional data
  const uint32_t table_end = af::kHeaderSize + 4 * af::kSectionEntrySize;
  uint32_t crc = af::crc32(std::span(bytes).subspan(0, af::kHeaderChecksumAt));
  crc = af::crc32(std::span(bytes).subspan(af::kHeaderSize, table_end - af::kHeaderSize), crc);
  for (int i = 0; i < 4; ++i) bytes[af::kHeaderChecksumAt + i] = std::byte(uint8_t(crc >> (8 * i)));
  EXPECT_TRUE(load(bytes).ok()) << load(bytes).message();
}

TEST(AssetCorruption, UnknownOptionalSectionIsSkipped) {
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  blobs.insert(blobs.begin() + 2,
               {af::fourcc("XTRA"), 0, std::vector<std::byte>(37, std::byte(7))});
  const std::vector<std::byte> file = af::encode_container(blobs);
  Result<std::shared_ptr<const Asset>> a = Asset::load_memory(file, "test.bwave");
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a.value()->data(), Asset::load_memory(small_bytes()).value()->data());
  Result<AssetFileLayout> layout = describe_asset_file(file);
  ASSERT_TRUE(layout.ok());
  ASSERT_EQ(layout->sections.size(), 5u);
  EXPECT_EQ(layout->sections[2].kind, "XTRA");
  EXPECT_FALSE(layout->sections[2].known);
}

TEST(AssetCorruption, UnknownRequiredSectionIsRefused) {
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  blobs.push_back({af::fourcc("XTRA"), af::kSectionRequired, std::vector<std::byte>(5)});
  const Status s = load(af::encode_container(blobs));
  EXPECT_EQ(s.code(), StatusCode::unsupported);
  EXPECT_TRUE(contains(s.message(), "'XTRA'")) << s.message();
  EXPECT_TRUE(contains(s.message(), "required")) << s.message();
}

TEST(AssetCorruption, MissingAndDuplicateSections) {
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  std::vector<af::SectionBlob> missing(blobs.begin(), blobs.begin() + 1);  // only META
  Status s = load(af::encode_container(missing));
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "'GRND' is missing")) << s.message();
  blobs.push_back(blobs[1]);
  s = load(af::encode_container(blobs));
  EXPECT_TRUE(contains(s.message(), "appears twice")) << s.message();
}

TEST(AssetCorruption, AbsurdFrameCount) {
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  put_u64(find(blobs, af::kKindFrameIndex)->bytes, 0, uint64_t(1) << 40);
  const Status s = load(af::encode_container(blobs));
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "section 'FIDX'")) << s.message();
  EXPECT_TRUE(contains(s.message(), "frame count 1099511627776")) << s.message();
}

TEST(AssetCorruption, AbsurdSectionSizeAndCounts) {
  // A section entry claiming 2^40 bytes, with a correct header checksum.
  std::vector<std::byte> bytes = small_bytes();
  put_u64(bytes, af::kHeaderSize + 16, uint64_t(1) << 40);  // first entry's size
  const uint32_t table_end = af::kHeaderSize + 4 * af::kSectionEntrySize;
  uint32_t crc = af::crc32(std::span(bytes).subspan(0, af::kHeaderChecksumAt));
  crc = af::crc32(std::span(bytes).subspan(af::kHeaderSize, table_end - af::kHeaderSize), crc);
  for (int i = 0; i < 4; ++i) bytes[af::kHeaderChecksumAt + i] = std::byte(uint8_t(crc >> (8 * i)));
  Status s = load(bytes);
  EXPECT_TRUE(contains(s.message(), "run past the end")) << s.message();

  // 2^32-1 ground points, and a 2^32-1-byte scene name.
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  std::vector<std::byte>& ground = find(blobs, af::kKindGround)->bytes;
  for (int i = 0; i < 4; ++i) ground[i] = std::byte(0xff);
  s = load(af::encode_container(blobs));
  EXPECT_TRUE(contains(s.message(), "section 'GRND'")) << s.message();
  blobs = sections_of(small_bytes());
  std::vector<std::byte>& meta = find(blobs, af::kKindMetadata)->bytes;
  for (int i = 0; i < 4; ++i) meta[i] = std::byte(0xff);
  s = load(af::encode_container(blobs));
  EXPECT_TRUE(contains(s.message(), "section 'META'")) << s.message();
  EXPECT_TRUE(contains(s.message(), "scene_name")) << s.message();
}

TEST(AssetCorruption, DecompressionBombIsRefusedBeforeDecompressing) {
  // Chunk 0 claims a decompressed size beyond the per-chunk cap.
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  std::vector<std::byte>& index = find(blobs, af::kKindFrameIndex)->bytes;
  put_u64(index, kIndexHeader + 4 + 8 + 8, uint64_t(1) << 36);  // frames, offset, stored, raw
  Status s = load(af::encode_container(blobs));
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "decompressed size 68719476736")) << s.message();

  // A size within the cap that disagrees with the zstd frame's own header.
  blobs = sections_of(small_bytes());
  std::vector<std::byte>& index2 = find(blobs, af::kKindFrameIndex)->bytes;
  put_u64(index2, kIndexHeader + 4 + 8 + 8, 1000);
  s = load(af::encode_container(blobs));
  EXPECT_TRUE(contains(s.message(), "does not declare the indexed size")) << s.message();
}

TEST(AssetCorruption, GarbageFrameDataWithValidChecksums) {
  // Replace the compressed chunks by bytes that are not zstd, fixing all checksums: the
  // zstd layer must refuse them.
  std::vector<af::SectionBlob> blobs = sections_of(small_bytes());
  std::vector<std::byte>& data = find(blobs, af::kKindFrameData)->bytes;
  for (size_t i = 0; i < data.size(); ++i) data[i] = std::byte(uint8_t(i * 37 + 11));
  const Status s = load(af::encode_container(blobs));
  EXPECT_EQ(s.code(), StatusCode::corrupt_data);
  EXPECT_TRUE(contains(s.message(), "section 'FDAT' chunk 0")) << s.message();
}

}  // namespace
}  // namespace breakwave
