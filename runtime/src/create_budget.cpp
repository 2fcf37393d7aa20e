// WaveInstance::create's budget (issue 15): every cost create derives from the asset is
// checked here, from counts, before create allocates anything large. Work at create is
// O(T log T) in the asset's contents by construction (foam.cpp, outline_lod.cpp); memory is
// estimate_create_cost(), refused over settings.limits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "breakwave/wave_instance.hpp"
#include "line_sampler.hpp"
#include "spray.hpp"

namespace breakwave {

namespace {

std::string mib(uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / double(1 << 20));
  return buf;
}

// Saturating: a hostile product must not wrap round to a small number.
uint64_t mul(uint64_t a, uint64_t b) { return b && a > UINT64_MAX / b ? UINT64_MAX : a * b; }
uint64_t add(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

}  // namespace

CreateCost estimate_create_cost(const Asset& asset, const WaveSettings& s) {
  const uint64_t n = s.lines, F = asset.frame_count(), T = asset.total_outline_vertices();
  const uint64_t V = asset.max_outline_vertices(), M = asset.max_splash_particles();
  const uint64_t K = noise_rows_for(s.lines, s.dk), L = s.noise.table_length;
  CreateCost c;
  c.line_vertices = mul(n, V);
  // Per vertex of a frame: points, points_x/y, foam (20 B), grown by push_back: all the
  // capacities a doubling vector asks for on the way sum to under 4 x its size.
  c.outline_bytes = add(mul(80, T), mul(32, F));
  // Per vertex of the largest frame: create's scratch (32 B: keep, stack, foam, prefix and
  // suffix extrema), per-build buffers (24 B a line: px, py, qx, qy, prev_of, next_of), the
  // output mesh (52 B a line: a SurfaceVertex, 2 triangles of indices), a worker's tiling and
  // line scratch (160 B); the foam's splash order and cells (48 B a candidate).
  c.build_bytes = add(
      add(mul(add(add(32 + 160, mul(24, n)), mul(sizeof(SurfaceVertex) + 24, n)), V), mul(48, M)),
      mul(64, n));
  // The spray's sources of every stored frame (grown by push_back: under 4 x), per-line
  // thresholds, records of passings and hashes, the frame index and the flights of the window;
  // no per-line emitter state (the spray is stateless).
  const uint64_t window =
      spray_window_ticks(s.spray, std::sqrt(double(s.world_scale)), 1.0 / s.tick_hz);
  c.spray_bytes = add(add(add(mul(4 * sizeof(SpraySystem::Source), asset.total_splash_particles()),
                              mul(4 + spray_record_bytes(window), n)),
                          mul(4, F + 1)),
                      mul(4 * 5, window));  // a flight: 5 floats a tick of the window
  // The fBm table (4 B an entry while the sampler is made) and the sampler's integer cumulative
  // sums (8 B an entry), the synthesis scratch, per-line cursors.
  c.noise_bytes = add(add(mul(12, mul(K, L + 1)), mul(272, L)), mul(36, n));
  // The water queries' height grids (water_queries.cpp: 4 cells per vertex of the longest
  // outline for every frame, at most 16 Mi floats) and each line's placement frame.
  c.query_bytes =
      add(mul(4, std::min<uint64_t>(mul(mul(4, std::max<uint64_t>(V, 1)), F), 16u << 20)),
          mul(2 * 20, n));
  // The build's sprite scratch (spray_scratch_sprites: every built line's slot) and the
  // output's sprites.
  c.sprite_bytes =
      s.spray.enabled
          ? mul(sizeof(SpraySprite),
                add(s.spray.max_sprites, spray_scratch_sprites(s.spray.max_sprites, s.lines)))
          : 0;
  for (uint64_t b : {c.outline_bytes, c.build_bytes, c.spray_bytes, c.noise_bytes, c.sprite_bytes,
                     c.query_bytes})
    c.bytes = add(c.bytes, b);
  return c;
}

Status check_create_budget(const Asset& asset, const WaveSettings& s) {
  const auto refuse = [](StatusCode code, std::string what) {
    return Status(code, "create: " + std::move(what));
  };
  const ResourceLimits& lim = s.limits;
  const uint64_t V = asset.max_outline_vertices(), M = asset.max_splash_particles();
  if (V > lim.max_outline_vertices)
    return refuse(StatusCode::invalid_argument,
                  "a frame of the asset has " + std::to_string(V) +
                      " outline vertices, over limits.max_outline_vertices (" +
                      std::to_string(lim.max_outline_vertices) + ")");
  if (M > lim.max_splash_particles)
    return refuse(StatusCode::invalid_argument,
                  "a frame of the asset has " + std::to_string(M) +
                      " splash particles, over limits.max_splash_particles (" +
                      std::to_string(lim.max_splash_particles) + ")");
  const CreateCost c = estimate_create_cost(asset, s);
  if (c.line_vertices > lim.max_line_vertices)
    return refuse(StatusCode::invalid_argument,
                  std::to_string(s.lines) + " lines x " + std::to_string(V) +
                      " outline vertices = " + std::to_string(c.line_vertices) +
                      ", over limits.max_line_vertices (" + std::to_string(lim.max_line_vertices) +
                      ")");
  // Indices are 32-bit: every vertex and index of a frame must be addressable.
  if (double(c.line_vertices) * 6.0 > double(UINT32_MAX))
    return refuse(StatusCode::invalid_argument,
                  "lines x outline vertices is too large for 32-bit indices");
  if (c.bytes > lim.max_create_bytes)
    return refuse(StatusCode::out_of_memory,
                  "would allocate about " + mib(c.bytes) + " (outlines " + mib(c.outline_bytes) +
                      ", build buffers " + mib(c.build_bytes) + ", spray state " +
                      mib(c.spray_bytes) + " for " +
                      std::to_string(asset.total_splash_particles()) + " splash particles, noise " +
                      mib(c.noise_bytes) + ", queries " + mib(c.query_bytes) + ", sprites " +
                      mib(c.sprite_bytes) + "), over limits.max_create_bytes (" +
                      mib(lim.max_create_bytes) + ")");

  // Coordinates: every stored point lies within the domain grown by its margin (the asset
  // was validated), so these bounds hold for every position a build derives from them.
  const AssetMetadata& m = asset.metadata();
  const double margin = asset_point_margin(m), scale = s.world_scale;
  const double reach =
      std::max({std::abs(m.domain_min.x - margin), std::abs(m.domain_max.x + margin),
                std::abs(m.domain_min.y - margin), std::abs(m.domain_max.y + margin)});
  const double sprite_reach = (double(s.spray.spread) + double(s.spray.size)) * scale;
  if (!(reach * scale + sprite_reach <= kMaxWorldCoordinate))
    return refuse(StatusCode::invalid_argument,
                  "world_scale x the asset's extent (and spray spread and size) reaches " +
                      std::to_string(reach * scale + sprite_reach) +
                      " m, beyond the 1e9 m a build keeps finite");
  if (!(double(s.lines) * double(s.line_spacing) * scale <= kMaxWorldCoordinate))
    return refuse(StatusCode::invalid_argument,
                  "lines x line_spacing x world_scale is beyond the 1e9 m a build keeps finite");
  // And the cheap direct check of what the bounds imply, once per stored vertex.
  for (size_t f = 0; f < asset.frame_count(); ++f)
    for (Vec2f p : asset.frame(f).outline)
      if (!(std::abs(double(p.x) * scale) <= kMaxWorldCoordinate &&
            std::abs(double(p.y) * scale) <= kMaxWorldCoordinate))
        return refuse(
            StatusCode::invalid_argument,
            "frame " + std::to_string(f) + " has an outline vertex beyond 1e9 m at world_scale");
  return {};
}

}  // namespace breakwave
