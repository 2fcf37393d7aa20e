// Loop finder (the seed paper's section 4): the segment <sa, sb> of a recording that plays
// back as a seamless loop.
//
// Every recorded outline is sampled at fixed x (outline_profile.hpp). The distance of two
// frames is D(a, b) = sqrt(mean_i [(top_a - top_b)^2 + w (low_a - low_b)^2] / (1 + w)),
// the RMS vertical distance along x plus, with weight w, the same for the lowest crossing,
// which differs from the top only where the wave overturns. The finder picks the pair with
// sb - sa in [min_periods, max_periods] wave periods whose wavemaker phases agree within
// phase_tolerance, minimising D(sa, sb). The asset stores frames sa .. sb-1; playback then
// shows frame sa where the simulation had sb, so D(sa, sb) is the seam error.
#pragma once

#include <cstdint>
#include <span>

#include "breakwave/bake/pipeline/outline_profile.hpp"
#include "breakwave/bake/pipeline/recording.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

struct LoopSettings {
  double period = 0;       // wavemaker period [s]; 0: no wavemaker (lengths from min/max_frames)
  double min_periods = 2;  // sb - sa >= min_periods * period
  double max_periods = 4;  // sb - sa <= max_periods * period (0: up to the whole recording)
  size_t min_frames = 2;   // without a wavemaker: sb - sa >= min_frames
  size_t max_frames = 0;   // without a wavemaker: sb - sa <= max_frames (0: no limit)
  double phase_tolerance = 0.15;  // |wrap(phase_b - phase_a)| <= this [rad]
  size_t first_frame = 0;         // earliest sa (e.g. skip frames still ramping up)
  int samples = 256;              // x samples over the outlines' extent
  double overturn_weight = 1;     // w above
};

struct LoopResult {
  uint32_t start = 0;           // sa: first stored frame (index into the recording)
  uint32_t end = 0;             // sb: one past the last stored frame; frame sb ~ frame sa
  double phase_error = 0;       // wrap(phase_sb - phase_sa) [rad]
  double seam_error_rms = 0;    // D(sa, sb) [m]
  double seam_error_max = 0;    // max_i of |top| and |low| differences between sa and sb [m]
  double frame_motion_rms = 0;  // median over the segment of D(i, i+1) [m]
  double frame_motion_max = 0;  // median over the segment of the max difference (i, i+1) [m]
  double wave_height = 0;       // median over x of (max - min over the segment of top) [m]
  size_t candidates = 0;        // pairs that met the length and phase conditions
};

// Fails with invalid_argument when the settings are out of range, the frames have empty
// outlines, or no pair meets the length and phase conditions (the message says why).
Result<LoopResult> find_loop(std::span<const RecordedFrame> frames, double frame_interval,
                             const LoopSettings& settings);

// The x samples find_loop compares outlines at: `samples` (>= 2) over the x extent of all
// the frames' outlines.
ProfileSampling loop_sampling(std::span<const RecordedFrame> frames, int samples);

}  // namespace breakwave::bake
