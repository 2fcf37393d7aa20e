// The seam blend (seam_blend.hpp): crossfading the loop's last frames into the run-up to its start.
#include "breakwave/bake/pipeline/seam_blend.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "breakwave/bake/pipeline/arc_length.hpp"
#include "breakwave/bake/pipeline/outline_profile.hpp"

namespace breakwave::bake {

namespace {

double smoothstep(double t) { return t * t * (3 - 2 * t); }

// w_j of the header for j = -1 .. N (w_{-1} = 0, w_N = 1).
double blend_weight(long j, uint32_t n) { return smoothstep(double(j + 1) / double(n + 1)); }

// (1 - w) b + w a, point by point at equal normalised arc length; as many points as the
// longer of the two has vertices.
std::vector<Vec2f> blend_outlines(std::span<const Vec2f> b, std::span<const Vec2f> a, double w) {
  const size_t count = std::max<size_t>({a.size(), b.size(), 2});
  std::vector<Vec2f> pa, pb;
  resample_by_arc_length(a, count, pa);
  resample_by_arc_length(b, count, pb);
  const auto wf = float(w);
  for (size_t m = 0; m < count; ++m)
    pb[m] = {pb[m].x + wf * (pa[m].x - pb[m].x), pb[m].y + wf * (pa[m].y - pb[m].y)};
  return pb;
}

}  // namespace

Result<SeamBlendResult> blend_seam(const Recording& recording, const LoopResult& loop,
                                   const LoopSettings& sampling, uint32_t frames,
                                   AssetData& asset) {
  const size_t F = asset.frames.size();
  if (loop.end <= loop.start || loop.end >= recording.frames.size() || F != loop.end - loop.start)
    return Status(StatusCode::invalid_argument,
                  "seam blend: the asset's " + std::to_string(F) +
                      " frames are not the loop segment <" + std::to_string(loop.start) + ", " +
                      std::to_string(loop.end) + "> of the recording of " +
                      std::to_string(recording.frames.size()) + " frames");
  SeamBlendResult out;
  out.frames = uint32_t(std::min<size_t>({frames, loop.start, F - 1}));
  const uint32_t n = out.frames;
  const std::span<const RecordedFrame> rec = recording.frames;

  // The jump each step of the blended stretch adds, Delta w_k D(A_k, B_k), k = 0 .. N.
  const ProfileSampling at = loop_sampling(rec, sampling.samples);
  const auto samples = size_t(sampling.samples);
  std::vector<float> ta(samples), la(samples), tb(samples), lb(samples);
  for (long k = 0; k <= long(n); ++k) {
    sample_profile(rec[size_t(loop.start - n + k)].outline, at, ta, la);
    sample_profile(rec[size_t(loop.end - n + k)].outline, at, tb, lb);
    const ProfileDistance d = profile_distance(ta, la, tb, lb, sampling.overturn_weight);
    const double dw = blend_weight(k, n) - blend_weight(k - 1, n);
    out.seam_error_max = std::max(out.seam_error_max, dw * d.max_abs);
    out.seam_error_rms = std::max(out.seam_error_rms, dw * std::sqrt(d.mean_square));
  }
  for (uint32_t j = 0; j < n; ++j) {
    AssetFrame& stored = asset.frames[F - n + j];
    stored.outline =
        blend_outlines(stored.outline, rec[loop.start - n + j].outline, blend_weight(j, n));
  }
  asset.meta.seam_error_max = out.seam_error_max;
  asset.meta.seam_error_rms = out.seam_error_rms;
  return out;
}

}  // namespace breakwave::bake
