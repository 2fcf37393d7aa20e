// The jump at a loop's wrap as a player sees it: on the runtime's output surface. A
// WaveInstance plays the asset; each line's vertices in one build are compared with the same
// line in the build before, and the displacement per stored frame the line moved on is
// compared between the steps that wrap (the line's frame index falls) and those that do not.
#pragma once

#include <cstdint>
#include <memory>

#include "breakwave/asset.hpp"
#include "breakwave/status.hpp"

namespace breakwave::testing {

// How a vertex of one build is matched to the line of the build before (vertex counts differ).
enum class SeamMatch : uint8_t {
  nearest,     // each vertex to the nearest point of the other build's line, both ways: how far
               //   the surface moved, whatever the vertices did along it
  arc_length,  // both lines resampled at `samples` equal steps of normalised arc length, point to
               //   point: also counts vertices sliding along the line when its length changes
};

struct SeamJumpSettings {
  uint32_t lines = 2;    // WaveInstance lines
  bool in_phase = true;  // noise amplitude 0: every line steps the same whole frames each tick
                         //   and wraps at the same build, so smoothing across lines has no part
  double loops = 3;      // how many times the lines run through the segment
  SeamMatch match = SeamMatch::nearest;
  uint32_t samples = 256;  // arc-length samples per line (SeamMatch::arc_length)
};

// Displacements [m per stored frame]: RMS and max over a line's matched points of the
// distance, divided by the frames the line moved on in that step.
struct SeamJump {
  double step_rms = 0, step_max = 0;  // means over the steps that do not wrap
  double worst_step_rms = 0,
         worst_step_max = 0;          // the largest of them: how far an ordinary step goes
  double wrap_rms = 0, wrap_max = 0;  // the largest over the steps that wrap
  uint64_t steps = 0, wraps = 0;
  double ratio_rms() const { return step_rms > 0 ? wrap_rms / step_rms : 0; }
  double ratio_max() const { return step_max > 0 ? wrap_max / step_max : 0; }
};

// Default WaveSettings but `lines`, spray and foam off, no culling; fails when the instance
// cannot be made or built, or no step wraps.
Result<SeamJump> measure_seam_jump(std::shared_ptr<const Asset> asset,
                                   const SeamJumpSettings& settings = {});
// The same for an asset made from `data` (Asset::from_data).
Result<SeamJump> measure_seam_jump(AssetData data, const SeamJumpSettings& settings = {});

}  // namespace breakwave::testing
