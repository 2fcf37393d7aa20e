// A synthetic wave asset the size of the default beach, built in memory for tests and the
// benchmark: a crest travelling along a 6 m flume whose lip curls over (plunges) in part of
// the segment, with splash candidates around the crest.
#pragma once

#include <cstdint>
#include <memory>

#include "breakwave/asset.hpp"

namespace breakwave::testing {

struct SyntheticAssetSpec {
  uint32_t frames = 400;         // stored frames in the loop segment
  float vertex_spacing = 0.02f;  // outline sample spacing along x [m] (6 m flume: ~300 vertices)
  uint32_t lip_vertices = 40;    // vertices in a fully grown curling lip
  uint32_t max_splash = 160;     // splash candidates per frame at the most
};

AssetData make_synthetic_asset_data(const SyntheticAssetSpec& spec = {});
std::shared_ptr<const Asset> make_synthetic_asset(const SyntheticAssetSpec& spec = {});

}  // namespace breakwave::testing
