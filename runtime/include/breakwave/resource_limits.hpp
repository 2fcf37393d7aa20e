// What WaveInstance::create may spend on one asset, like libpng's user limits: create checks
// the asset against these (and the settings) before it allocates anything large, and refuses
// with a Status naming the limit. A caller that trusts its assets and needs more raises them.
#pragma once

#include <cstdint>

#include "breakwave/status.hpp"

namespace breakwave {

class Asset;
struct WaveSettings;

struct ResourceLimits {
  uint64_t max_outline_vertices = uint64_t(1) << 20;  // in any one stored frame
  uint64_t max_splash_particles = uint64_t(1) << 20;  // in any one stored frame
  uint64_t max_line_vertices = uint64_t(1)
                               << 24;  // lines x the largest outline: surface vertices of a build
  uint64_t max_create_bytes = uint64_t(1)
                              << 30;  // estimate_create_cost().bytes: create plus the first build
};

// What create and the first build would allocate for `asset` under `settings`, from counts
// alone, in bytes: an upper bound on all they ask for (allocation_test checks it):
//   outlines  80 T + 32 F                T outline vertices in all F frames (x, y, foam; growth)
//   scratch   (192 + 24 n + 52 n) V + 48 M + 64 n  per-build buffers, output mesh, worker scratch
//   spray     4 S sizeof(Source) + (28 + 4 W) n + 4 (F + 1) + 20 W  the spray's sources
//             (stateless: no per-line emitter state), thresholds, each line's record of births
//             over the W ticks of its window, the frame index, the flights by age
//   noise     12 K (L + 1) + 272 L + 36 n          the line sampler's table (K rows, length L)
//   queries   4 min(4 V F, 2^24) + 40 n            the water queries' height grids
//   sprites   44 (max_sprites + max(max_sprites, min(8 max_sprites, 64 n), 8 n))  scratch, output
// with n lines, V the largest outline of a frame, M the largest splash count of a frame, S
// the splash particles of all frames and W the spray's longest lifespan in ticks
// (create_budget.cpp has each term's reason).
struct CreateCost {
  uint64_t line_vertices = 0;  // n V
  uint64_t outline_bytes = 0, build_bytes = 0, spray_bytes = 0, noise_bytes = 0, sprite_bytes = 0,
           query_bytes = 0;
  uint64_t bytes = 0;  // the sum
};
CreateCost estimate_create_cost(const Asset& asset, const WaveSettings& settings);

// Refuses (invalid_argument / out_of_memory) what is over `settings.limits`, or what would
// put a coordinate of a build beyond float-safe range (kMaxWorldCoordinate). O(T) in the asset.
Status check_create_budget(const Asset& asset, const WaveSettings& settings);

// The largest |coordinate| [m, world] a build may produce: differences and cross products of
// coordinates this size stay finite in float (normals square them: 192 x (1e9)^4 < 3.4e38).
inline constexpr double kMaxWorldCoordinate = 1e9;

}  // namespace breakwave
