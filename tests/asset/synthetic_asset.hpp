// Synthetic assets for the asset tests, the CLI tests and the asset benchmark.
#pragma once

#include <cstdint>

#include "breakwave/asset.hpp"

namespace breakwave::test {

struct SyntheticAssetSpec {
  uint32_t frames = 300;
  uint32_t outline_vertices = 300;  // per frame, varies by a few from frame to frame
  uint32_t splash_particles = 100;  // per frame, ids slide so some appear and vanish
  uint64_t seed = 1;
};

// A wave-like loop: a travelling crest that overturns (several y for one x), sub-l0 jitter
// as an MPS outline has, and ballistic splash particles with stable ids.
AssetData make_synthetic_asset(const SyntheticAssetSpec& spec);

// Small enough that per-byte truncation and per-bit flips stay fast, big enough to have
// two frame chunks, an overturning outline, splash particles and an empty frame.
AssetData make_small_asset();

}  // namespace breakwave::test
