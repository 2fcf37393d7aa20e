// Seam blend: the loop segment's last frames crossfaded into the frames that led up to its
// start, so that the wrap from the last stored frame to the first is an ordinary step.
//
// The asset stores recording frames sa .. sb-1 and plays sa after sb-1, where the simulation
// had sb: the loop jumps by D(sa, sb), the seam error (loop_finder.hpp). The recording also
// holds the frames before sa, which run into sa. So stored frame F - N + j, j = 0 .. N-1
// (recording frame B_j = sb - N + j), becomes
//     (1 - w_j) B_j + w_j A_j,   A_j = recording frame sa - N + j,   w_j = smoothstep((j + 1) / (N
//     + 1)),
// the two outlines matched by normalised arc length (arc_length.hpp). The last stored frame is
// then nearly sa - 1, and the jump is spread over N + 1 steps: the step into position k adds
// (w_k - w_{k-1}) (A_k - B_k) to a blend of the two recorded motions (w_{-1} = 0, w_N = 1,
// A_N = sa, B_N = sb), at most 1.5 / (N + 1) of the seam error.
//
// Splash candidates stay as recorded: they are particles of their own frame (a particle of
// B_j is not the one with that id in A_j), and spray follows its sources, so the candidates
// need no crossfade for the surface to be continuous.
#pragma once

#include <cstdint>

#include "breakwave/asset.hpp"
#include "breakwave/bake/pipeline/loop_finder.hpp"
#include "breakwave/bake/pipeline/recording.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

struct SeamBlendResult {
  uint32_t frames = 0;  // N blended: the request, at most sa (frames before the loop) and F - 1
  double seam_error_max = 0;  // after the blend: the largest jump a step adds, max over samples [m]
  double seam_error_rms = 0;  // the same, RMS over samples: max_k (w_k - w_{k-1}) D(A_k, B_k) [m]
};

// Blends the last `frames` stored frames of `asset` (built by build_asset from `recording` and
// `loop`) and sets its metadata's seam_error_max / rms to the result's (with 0 frames: the
// loop's own D(sa, sb)). Distances are measured as find_loop does, with `sampling`'s samples
// and overturn_weight. Fails with invalid_argument when the asset's frames are not the loop's
// segment of the recording, naming the count.
Result<SeamBlendResult> blend_seam(const Recording& recording, const LoopResult& loop,
                                   const LoopSettings& sampling, uint32_t frames, AssetData& asset);

}  // namespace breakwave::bake
