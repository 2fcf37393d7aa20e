// The contents of one frame chunk, before zstd: counts, then each quantity as its own
// stream of zigzag varint residuals, so zstd sees similar numbers side by side.
//
//   counts      per frame: outline vertex count, splash particle count
//   outline.x   per frame, per vertex: x - previous vertex's x (first: x)       [units]
//   outline.y   the same for y
//   splash.id   per frame, per particle: id - previous particle's id (first: id)
//   splash.x/y/n/vx/vy   per particle: value - prediction, one stream per quantity
//
// A splash particle's prediction comes from the particle with the same id in the previous
// frame of the chunk (B) and the one before (A): position and velocity, which change smoothly
// under gravity, continue linearly, 2B - A; n/n0, which is noisy, stays, B. Without a B it is the
// previous particle of the same frame, and 0 for the first. Encoder and decoder derive the same
// references from the ids.
#include <algorithm>
#include <cmath>

#include "asset_bytes.hpp"
#include "asset_format.hpp"

namespace breakwave::asset_format {

namespace {

constexpr int kChannels = 5;  // x, y, n/n0, vx, vy
constexpr const char* kChannelName[kChannels] = {"splash.x", "splash.y", "splash.density_ratio",
                                                 "splash.vx", "splash.vy"};

// Channel c of a particle, in the order above.
float* channel(SplashParticle& s, int c) {
  return c == 0 ? &s.x : c == 1 ? &s.y : c == 2 ? &s.density_ratio : c == 3 ? &s.vx : &s.vy;
}

// ref[k]: index (within the chunk) of the particle with k's id in the previous frame, or -1.
// Both lists are sorted by id in a valid asset; the forward walk is also well defined
// (if less helpful) when they are not.
void link_previous_frame(std::span<const uint32_t> ids, std::span<const size_t> frame_start,
                         std::vector<int64_t>& ref) {
  ref.assign(ids.size(), -1);
  for (size_t f = 1; f + 1 < frame_start.size(); ++f) {
    size_t j = frame_start[f - 1];
    const size_t j_end = frame_start[f];
    for (size_t k = frame_start[f]; k < frame_start[f + 1]; ++k) {
      while (j < j_end && ids[j] < ids[k]) ++j;
      if (j < j_end && ids[j] == ids[k]) ref[k] = int64_t(j);
    }
  }
}

int64_t predict(int c, size_t k, bool first_in_frame, std::span<const int64_t> value,
                std::span<const int64_t> ref) {
  const int64_t b = ref[k];
  if (b >= 0) {
    const int64_t a = ref[size_t(b)];
    if (c != 2 && a >= 0) return 2 * value[size_t(b)] - value[size_t(a)];
    return value[size_t(b)];
  }
  return first_in_frame ? 0 : value[k - 1];
}

double channel_step(int c, const Quantizer& q) {
  return c < 2 ? q.step : c == 2 ? q.density_step : q.velocity_step;
}

}  // namespace

int64_t to_units(float v, double origin, double step) {
  const double u = std::round((double(v) - origin) / step);
  return static_cast<int64_t>(std::clamp(u, double(-kMaxUnits), double(kMaxUnits)));
}

float from_units(int64_t u, double origin, double step) {
  return static_cast<float>(origin + double(u) * step);
}

Result<std::vector<std::byte>> encode_chunk(std::span<const AssetFrame> frames,
                                            const Quantizer& q) {
  std::vector<std::byte> out;
  ByteWriter w(out);
  std::vector<size_t> frame_start{0};
  std::vector<uint32_t> ids;
  for (const AssetFrame& f : frames) {
    w.varint(f.outline.size());
    w.varint(f.splash.size());
    frame_start.push_back(frame_start.back() + f.splash.size());
    for (const SplashParticle& s : f.splash) ids.push_back(s.id);
  }
  for (int axis = 0; axis < 2; ++axis)
    for (const AssetFrame& f : frames) {
      int64_t prev = 0;
      for (Vec2f p : f.outline) {
        const int64_t u =
            axis == 0 ? to_units(p.x, q.origin_x, q.step) : to_units(p.y, q.origin_y, q.step);
        w.varint(zigzag(u - prev));
        prev = u;
      }
    }
  for (const AssetFrame& f : frames) {
    int64_t prev = 0;
    for (const SplashParticle& s : f.splash) {
      w.varint(zigzag(int64_t(s.id) - prev));
      prev = s.id;
    }
  }
  std::vector<int64_t> ref;
  link_previous_frame(ids, frame_start, ref);
  std::vector<int64_t> value(ids.size());
  for (int c = 0; c < kChannels; ++c) {
    size_t k = 0;
    for (const AssetFrame& f : frames)
      for (SplashParticle s : f.splash) {
        const double v = *channel(s, c);
        const double origin = c == 0 ? q.origin_x : c == 1 ? q.origin_y : 0.0;
        const double u = std::round((v - origin) / channel_step(c, q));
        if (!(std::abs(u) <= double(kMaxUnits)))
          return Status(StatusCode::invalid_argument,
                        std::string(kChannelName[c]) + " of splash particle " +
                            std::to_string(s.id) + " is too large to store");
        value[k++] = int64_t(u);
      }
    for (size_t f = 0; f + 1 < frame_start.size(); ++f)
      for (size_t i = frame_start[f]; i < frame_start[f + 1]; ++i)
        w.varint(zigzag(value[i] - predict(c, i, i == frame_start[f], value, ref)));
  }
  return out;
}

Status decode_chunk(std::span<const std::byte> raw, const std::string& where, const Quantizer& q,
                    ChunkScratch& scratch, std::span<AssetFrame> out) {
  ByteReader r(raw, 0, where);
  std::vector<size_t>& frame_start = scratch.frame_start;
  frame_start.assign(1, 0);
  uint64_t need = 0;  // the fewest bytes the counts so far imply
  for (AssetFrame& f : out) {
    uint64_t nv = 0, ns = 0;
    const uint64_t at = r.position();
    r.varint(nv, "outline_count");
    r.varint(ns, "splash_count");
    if (!r.ok()) return r.status();
    if (nv > raw.size() / kMinVertexBytes || ns > raw.size() / kMinSplashBytes ||
        (need += nv * kMinVertexBytes + ns * kMinSplashBytes) > r.remaining())
      return Status(StatusCode::corrupt_data,
                    where + " at byte " + std::to_string(at) + ": " + std::to_string(nv) +
                        " vertices and " + std::to_string(ns) + " particles do not fit the " +
                        std::to_string(r.remaining()) + " bytes left");
    f.outline.resize(size_t(nv));
    f.splash.resize(size_t(ns));
    frame_start.push_back(frame_start.back() + size_t(ns));
  }
  // Reads a residual and adds it to a prediction, refusing anything outside +-kMaxUnits
  // (which also keeps every sum far from int64 overflow).
  const auto residual = [&r](int64_t pred, int64_t& u, const char* field) {
    uint64_t z = 0;
    const uint64_t at = r.position();
    if (!r.varint(z, field)) return false;
    const int64_t d = unzigzag(z);
    if (d < -4 * kMaxUnits || d > 4 * kMaxUnits || pred + d < -kMaxUnits || pred + d > kMaxUnits)
      return r.fail_at(at, StatusCode::corrupt_data,
                       std::string("'") + field + "' is outside the quantization range");
    u = pred + d;
    return true;
  };
  // A coordinate must decode to a finite value within +-kMaxAssetCoordinate: a huge step
  // (or origin) would otherwise put float infinities or 1e30-metre points into the frames.
  const auto coordinate = [&r, &q](int64_t u, double origin, float& dst, const char* field) {
    const double v = origin + double(u) * q.step;
    if (!(std::abs(v) <= kMaxAssetCoordinate))
      return r.fail_at(r.position(), StatusCode::corrupt_data,
                       std::string("'") + field + "' decodes to " + number_text(v) +
                           " m (origin + units x quantization step " + number_text(q.step) +
                           "), beyond +-1e6 m");
    dst = static_cast<float>(v);
    return true;
  };
  for (int axis = 0; axis < 2; ++axis)
    for (AssetFrame& f : out) {
      int64_t u = 0;
      for (Vec2f& p : f.outline) {
        const char* field = axis == 0 ? "outline.x" : "outline.y";
        if (!residual(u, u, field) ||
            !coordinate(u, axis == 0 ? q.origin_x : q.origin_y, axis == 0 ? p.x : p.y, field))
          return r.status();
      }
    }
  std::vector<uint32_t>& ids = scratch.ids;
  ids.clear();
  for (AssetFrame& f : out) {
    int64_t id = 0;
    for (SplashParticle& s : f.splash) {
      uint64_t z = 0;
      const uint64_t at = r.position();
      if (!r.varint(z, "splash.id")) return r.status();
      const int64_t d = unzigzag(z);
      if (d < -int64_t(UINT32_MAX) || d > int64_t(UINT32_MAX) || id + d < 0 ||
          id + d > int64_t(UINT32_MAX))
        return Status(StatusCode::corrupt_data,
                      where + " at byte " + std::to_string(at) + ": splash id out of range");
      id += d;
      s.id = uint32_t(id);
      ids.push_back(s.id);
    }
  }
  link_previous_frame(ids, frame_start, scratch.ref);
  std::vector<int64_t>& value = scratch.value;
  value.assign(ids.size(), 0);
  for (int c = 0; c < kChannels; ++c) {
    size_t k = 0;
    for (size_t f = 0; f < out.size(); ++f)
      for (SplashParticle& s : out[f].splash) {
        const int64_t pred = predict(c, k, k == frame_start[f], value, scratch.ref);
        if (!residual(pred, value[k], kChannelName[c])) return r.status();
        if (c < 2) {
          if (!coordinate(value[k], c == 0 ? q.origin_x : q.origin_y, c == 0 ? s.x : s.y,
                          kChannelName[c]))
            return r.status();
        } else {
          *channel(s, c) = from_units(value[k], 0.0, channel_step(c, q));
        }
        ++k;
      }
  }
  if (r.remaining() != 0)
    return Status(StatusCode::corrupt_data, where + " at byte " + std::to_string(r.position()) +
                                                ": " + std::to_string(r.remaining()) +
                                                " unexpected trailing bytes");
  return {};
}

}  // namespace breakwave::asset_format
