// A procedural stand-in for the runtime's output: a travelling crest with foam and spray
// over a sloping beach. Used by the engine's image tests (whose pictures must not change
// when the runtime's physics does) and by `breakwave-bench --synthetic`.
#pragma once

#include <cstdint>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"

namespace breakwave::engine {

struct SyntheticWave {
  uint32_t lines = 64;     // along z
  uint32_t samples = 128;  // vertices per line along x
  float x_min = 0.0f, x_max = 3.0f;
  float z_min = 0.0f, z_max = 2.0f;
  float depth = 0.4f;    // still-water depth at x_min [m]; the surface is y = 0
  float height = 0.15f;  // crest height [m]
  float speed = 0.6f;    // crest speed [m/s]
  uint32_t sprites = 400;
  uint64_t seed = 1;
};

// Fills `out` (reusing its buffers) with the surface at time t [s].
void make_synthetic_frame(const SyntheticWave& wave, double t, FrameGeometry& out);

// The beach under it: flat at -depth, then a slope that rises out of the water.
std::vector<Vec2f> synthetic_ground_profile(const SyntheticWave& wave);

// A small loopable 2D asset for the runtime to expand: `frames` stored frames of a
// periodic train of steep crests (period = the whole segment, so the loop is seamless),
// `samples` outline vertices each, splash candidates riding the crests with stable ids
// (each one's n/n0 falls through the runtime's spray thresholds once per segment, so the
// runtime throws spray from them).
// Uses x_min, x_max, depth, height and seed of `wave`; lines and z are the runtime's.
AssetData synthetic_asset(const SyntheticWave& wave, uint32_t frames = 48, uint32_t samples = 200);

}  // namespace breakwave::engine
