// FIDX + FDAT: the loop segment's frames, quantized, delta-coded and zstd-compressed in
// chunks of kFramesPerChunk frames. The index lists each chunk's place and sizes, so a
// reader can bound every chunk before touching it and could decode chunks lazily or in
// parallel. docs/asset-format.md specifies the chunk layout decoded here.
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "asset_bytes.hpp"
#include "asset_format.hpp"

namespace breakwave::asset_format {

namespace {

constexpr uint64_t kIndexHeaderSize = 8 + 4 + 4 + 5 * 8;
constexpr uint64_t kIndexEntrySize = 4 + 8 + 8 + 8;
// A stored coordinate is within +-kMaxAssetCoordinate, so the origin (the smallest one) is
// too, and a step above it could only encode the origin itself.
constexpr double kMaxAbsOrigin = kMaxAssetCoordinate;
constexpr double kMaxStep = kMaxAssetCoordinate;

struct ZstdCCtxFree {
  void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};
struct ZstdDCtxFree {
  void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); }
};

}  // namespace

Quantizer choose_quantizer(const AssetData& data) {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  const auto add = [&](float x, float y) {
    lo_x = std::min(lo_x, double(x));
    lo_y = std::min(lo_y, double(y));
    hi_x = std::max(hi_x, double(x));
    hi_y = std::max(hi_y, double(y));
  };
  for (const AssetFrame& f : data.frames) {
    for (Vec2f p : f.outline) add(p.x, p.y);
    for (const SplashParticle& s : f.splash) add(s.x, s.y);
  }
  Quantizer q;
  if (!(lo_x <= hi_x)) return q;  // no points at all
  q.origin_x = lo_x;
  q.origin_y = lo_y;
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  const double l0 = data.meta.particle_spacing;
  q.step = l0 > 0 ? l0 / kStepsPerSpacing : extent / double(1 << 24);
  q.step = std::max(q.step, extent / double(kMaxUnits));  // every unit count fits
  if (!(q.step > 0)) q.step = 1;                          // all points coincide
  return q;
}

Result<FrameSections> encode_frames(const AssetData& data) {
  const Quantizer q = choose_quantizer(data);
  if (std::abs(q.origin_x) > kMaxAbsOrigin || std::abs(q.origin_y) > kMaxAbsOrigin ||
      q.step > kMaxStep)
    return Status(StatusCode::invalid_argument,
                  "frame coordinates or particle spacing are too large to quantize");
  if (data.frames.size() > kMaxFrames)
    return Status(StatusCode::invalid_argument, std::to_string(data.frames.size()) +
                                                    " frames, more than the format's limit of " +
                                                    std::to_string(kMaxFrames));
  std::unique_ptr<ZSTD_CCtx, ZstdCCtxFree> cctx(ZSTD_createCCtx());
  if (!cctx) return Status(StatusCode::out_of_memory, "cannot create a zstd compressor");
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);  // per-chunk XXH64, for lazy loads

  const uint64_t n = data.frames.size();
  const uint32_t chunks = static_cast<uint32_t>((n + kFramesPerChunk - 1) / kFramesPerChunk);
  FrameSections out;
  ByteWriter idx(out.index);
  idx.u64(n);
  idx.u32(kFramesPerChunk);
  idx.u32(chunks);
  idx.f64(q.origin_x);
  idx.f64(q.origin_y);
  idx.f64(q.step);
  idx.f64(q.density_step);
  idx.f64(q.velocity_step);
  std::vector<std::byte> compressed;
  for (uint32_t c = 0; c < chunks; ++c) {
    const size_t first = size_t(c) * kFramesPerChunk;
    const size_t count = std::min<size_t>(kFramesPerChunk, n - first);
    Result<std::vector<std::byte>> encoded =
        encode_chunk(std::span(data.frames).subspan(first, count), q);
    if (!encoded) return encoded.status();
    const std::vector<std::byte>& raw = encoded.value();
    if (raw.size() > kMaxChunkRawBytes)
      return Status(StatusCode::invalid_argument, "frames " + std::to_string(first) + ".." +
                                                      std::to_string(first + count) +
                                                      " encode to " + std::to_string(raw.size()) +
                                                      " bytes, more than a chunk may hold (" +
                                                      std::to_string(kMaxChunkRawBytes) + ")");
    compressed.resize(ZSTD_compressBound(raw.size()));
    const size_t z =
        ZSTD_compress2(cctx.get(), compressed.data(), compressed.size(), raw.data(), raw.size());
    if (ZSTD_isError(z))
      return Status(StatusCode::internal,
                    std::string("zstd compression failed: ") + ZSTD_getErrorName(z));
    idx.u32(static_cast<uint32_t>(count));
    idx.u64(out.data.size());
    idx.u64(z);
    idx.u64(raw.size());
    out.data.insert(out.data.end(), compressed.begin(), compressed.begin() + ptrdiff_t(z));
  }
  return out;
}

namespace {

struct ChunkEntry {
  uint32_t frames = 0;
  uint64_t offset = 0, stored = 0, raw = 0;
};

struct FrameIndex {
  FrameIndexInfo info;
  std::vector<ChunkEntry> chunks;
};

Result<FrameIndex> parse_index(const Section& index, const Section& data, const std::string& name) {
  const std::string where = name + ": section 'FIDX'";
  ByteReader r(index.bytes, index.offset, where);
  FrameIndex fi;
  FrameIndexInfo& info = fi.info;
  Quantizer& q = info.quantizer;
  r.u64(info.frame_count, "frame_count");
  r.u32(info.frames_per_chunk, "frames_per_chunk");
  r.u32(info.chunk_count, "chunk_count");
  r.f64(q.origin_x, "origin_x");
  r.f64(q.origin_y, "origin_y");
  r.f64(q.step, "step");
  r.f64(q.density_step, "density_step");
  r.f64(q.velocity_step, "velocity_step");
  if (!r.ok()) return r.status();
  const auto bad = [&](uint64_t at, const std::string& what) {
    return Status(StatusCode::corrupt_data,
                  where + " at byte " + std::to_string(index.offset + at) + ": " + what);
  };
  if (info.frame_count == 0 || info.frame_count > kMaxFrames)
    return bad(0, "frame count " + std::to_string(info.frame_count) + " is outside [1, " +
                      std::to_string(kMaxFrames) + "]");
  if (info.frames_per_chunk == 0 || info.frames_per_chunk > kMaxFramesPerChunk)
    return bad(8, "frames per chunk " + std::to_string(info.frames_per_chunk) + " is outside [1, " +
                      std::to_string(kMaxFramesPerChunk) + "]");
  const uint64_t want_chunks =
      (info.frame_count + info.frames_per_chunk - 1) / info.frames_per_chunk;
  if (info.chunk_count != want_chunks)
    return bad(12, std::to_string(info.chunk_count) + " chunks, but " +
                       std::to_string(info.frame_count) + " frames in chunks of " +
                       std::to_string(info.frames_per_chunk) + " need " +
                       std::to_string(want_chunks));
  if (index.bytes.size() != kIndexHeaderSize + kIndexEntrySize * info.chunk_count)
    return bad(12, "section is " + std::to_string(index.bytes.size()) + " bytes, " +
                       std::to_string(info.chunk_count) + " chunks need " +
                       std::to_string(kIndexHeaderSize + kIndexEntrySize * info.chunk_count));
  if (!std::isfinite(q.origin_x) || !std::isfinite(q.origin_y) ||
      std::abs(q.origin_x) > kMaxAbsOrigin || std::abs(q.origin_y) > kMaxAbsOrigin)
    return bad(16, "quantization origin is not a finite number within +-1e6 m");
  if (!(q.step > 0) || !(q.step <= kMaxStep))
    return bad(32, "quantization step (" + number_text(q.step) + ") is not a number in (0, 1e6] m");
  if (!(q.density_step > 0) || !(q.density_step <= 1) || !(q.velocity_step > 0) ||
      !(q.velocity_step <= 1))
    return bad(40, "density or velocity step is not a number in (0, 1]");

  fi.chunks.resize(info.chunk_count);
  uint64_t frames_left = info.frame_count;
  for (uint32_t c = 0; c < info.chunk_count; ++c) {
    ChunkEntry& e = fi.chunks[c];
    const uint64_t at = r.position();
    r.u32(e.frames, "chunk.frames");
    r.u64(e.offset, "chunk.offset");
    r.u64(e.stored, "chunk.stored_size");
    r.u64(e.raw, "chunk.raw_size");
    if (!r.ok()) return r.status();
    const std::string chunk = "chunk " + std::to_string(c) + ": ";
    const uint64_t want_frames = std::min<uint64_t>(info.frames_per_chunk, frames_left);
    if (e.frames != want_frames)
      return bad(at, chunk + std::to_string(e.frames) + " frames, expected " +
                         std::to_string(want_frames));
    if (e.offset != info.stored_bytes)
      return bad(at + 4, chunk + "offset " + std::to_string(e.offset) + ", expected " +
                             std::to_string(info.stored_bytes) + " (chunks are contiguous)");
    if (e.stored == 0 || e.stored > data.bytes.size() - e.offset)
      return bad(at + 12, chunk + std::to_string(e.stored) + " stored bytes from FDAT byte " +
                              std::to_string(e.offset) + " do not fit the " +
                              std::to_string(data.bytes.size()) + "-byte FDAT section");
    if (e.raw < 2 * uint64_t(e.frames) || e.raw > kMaxChunkRawBytes)
      return bad(at + 20, chunk + "decompressed size " + std::to_string(e.raw) + " is outside [" +
                              std::to_string(2 * uint64_t(e.frames)) + ", " +
                              std::to_string(kMaxChunkRawBytes) + "]");
    info.raw_bytes += e.raw;
    if (info.raw_bytes > kMaxTotalRawBytes)
      return bad(at + 20, chunk + "decompressed frame data exceeds the limit of " +
                              std::to_string(kMaxTotalRawBytes) + " bytes");
    info.stored_bytes += e.stored;
    frames_left -= e.frames;
  }
  if (info.stored_bytes != data.bytes.size())
    return Status(StatusCode::corrupt_data,
                  name + ": section 'FDAT' at byte " + std::to_string(data.offset) + ": " +
                      std::to_string(data.bytes.size()) + " bytes, the chunks account for " +
                      std::to_string(info.stored_bytes));
  return fi;
}

}  // namespace

Result<FrameIndexInfo> read_frame_index(const Section& index, const Section& data,
                                        const std::string& name) {
  Result<FrameIndex> fi = parse_index(index, data, name);
  if (!fi) return fi.status();
  return fi->info;
}

Status decode_frames(const Section& index, const Section& data, const std::string& name,
                     std::vector<AssetFrame>& out) {
  Result<FrameIndex> parsed = parse_index(index, data, name);
  if (!parsed) return parsed.status();
  const FrameIndex& fi = parsed.value();
  std::unique_ptr<ZSTD_DCtx, ZstdDCtxFree> dctx(ZSTD_createDCtx());
  if (!dctx) return Status(StatusCode::out_of_memory, "cannot create a zstd decompressor");
  out.clear();
  out.resize(static_cast<size_t>(fi.info.frame_count));
  std::vector<std::byte> raw;
  ChunkScratch scratch;
  size_t first = 0;
  for (size_t c = 0; c < fi.chunks.size(); ++c) {
    const ChunkEntry& e = fi.chunks[c];
    const std::string where = name + ": section 'FDAT' chunk " + std::to_string(c) + " (frames " +
                              std::to_string(first) + ".." + std::to_string(first + e.frames) + ")";
    const uint64_t at = data.offset + e.offset;
    const auto bad = [&](const std::string& what) {
      return Status(StatusCode::corrupt_data,
                    where + " at byte " + std::to_string(at) + ": " + what);
    };
    const std::span<const std::byte> z =
        data.bytes.subspan(static_cast<size_t>(e.offset), static_cast<size_t>(e.stored));
    // One zstd frame exactly filling the chunk, whose declared size matches the index;
    // checked before any decompression so a bomb never gets a buffer.
    const size_t frame_size = ZSTD_findFrameCompressedSize(z.data(), z.size());
    if (ZSTD_isError(frame_size) || frame_size != z.size())
      return bad("not a single zstd frame of " + std::to_string(z.size()) + " bytes");
    const unsigned long long content = ZSTD_getFrameContentSize(z.data(), z.size());
    if (content == ZSTD_CONTENTSIZE_UNKNOWN || content == ZSTD_CONTENTSIZE_ERROR ||
        content != e.raw)
      return bad("zstd frame does not declare the indexed size of " + std::to_string(e.raw) +
                 " bytes");
    raw.resize(static_cast<size_t>(e.raw));
    const size_t got = ZSTD_decompressDCtx(dctx.get(), raw.data(), raw.size(), z.data(), z.size());
    if (ZSTD_isError(got) || got != e.raw)
      return bad(std::string("zstd: ") +
                 (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short decompression"));
    const std::string raw_where = where + ", decompressed";
    if (Status s = decode_chunk(raw, raw_where, fi.info.quantizer, scratch,
                                std::span(out).subspan(first, e.frames));
        !s.ok())
      return s;
    first += e.frames;
  }
  return {};
}

}  // namespace breakwave::asset_format
