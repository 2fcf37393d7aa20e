// AssetBuilder: the loop segment of a recording, the ground profile and metadata ->
// breakwave::AssetData, ready for breakwave::write_asset_file.
#pragma once

#include <span>

#include "breakwave/asset.hpp"
#include "breakwave/bake/pipeline/loop_finder.hpp"
#include "breakwave/bake/pipeline/recording.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

// `meta` carries what only the caller knows: scene_name, domain_min/max, wavemaker_period,
// bake_settings, and optionally wave_height (0: the loop finder's estimate) and
// tool_version (empty: this build's). The builder sets particle_spacing, frame_interval,
// loop_start/end and the seam and motion errors from `recording` and `loop`, and copies
// frames loop.start .. loop.end-1 (outline and splash candidates) in order.
// Fails with invalid_argument when the loop does not lie inside the recording, a frame of
// the segment has an empty outline or unsorted splash ids, the ground profile is not
// finite, or the result fails breakwave::validate_asset_data (e.g. domain_min above
// domain_max); the message names the frame or field.
Result<AssetData> build_asset(const Recording& recording, const LoopResult& loop,
                              std::span<const Vec2f> ground_profile, AssetMetadata meta);

}  // namespace breakwave::bake
