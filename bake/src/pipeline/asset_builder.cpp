// Building AssetData from a recording's loop segment.
#include "breakwave/bake/pipeline/asset_builder.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "breakwave/bake/version.hpp"

namespace breakwave::bake {

Result<AssetData> build_asset(const Recording& recording, const LoopResult& loop,
                              std::span<const Vec2f> ground_profile, AssetMetadata meta) {
  const auto bad = [](std::string what) {
    return Status(StatusCode::invalid_argument, "asset builder: " + std::move(what));
  };
  const size_t n = recording.frames.size();
  if (!(loop.start < loop.end) || loop.end >= n)
    return bad("loop <" + std::to_string(loop.start) + ", " + std::to_string(loop.end) +
               "> does not lie inside the recording of " + std::to_string(n) + " frames");
  if (!(recording.frame_interval > 0)) return bad("recording has no positive frame_interval");
  for (size_t k = 0; k < ground_profile.size(); ++k)
    if (!std::isfinite(ground_profile[k].x) || !std::isfinite(ground_profile[k].y))
      return bad("ground profile point " + std::to_string(k) + " is not finite");

  AssetData data;
  meta.particle_spacing = recording.l0;
  meta.frame_interval = recording.frame_interval;
  meta.loop_start = loop.start;
  meta.loop_end = loop.end;
  meta.seam_error_max = loop.seam_error_max;
  meta.seam_error_rms = loop.seam_error_rms;
  meta.frame_motion_rms = loop.frame_motion_rms;
  if (meta.wave_height == 0) meta.wave_height = loop.wave_height;
  if (meta.tool_version.empty()) meta.tool_version = tool_version();
  data.meta = std::move(meta);
  data.ground_profile.assign(ground_profile.begin(), ground_profile.end());
  data.frames.reserve(loop.end - loop.start);
  for (size_t f = loop.start; f < loop.end; ++f) {
    const RecordedFrame& in = recording.frames[f];
    if (in.outline.empty()) return bad("frame " + std::to_string(f) + " has an empty outline");
    for (size_t k = 1; k < in.splash.size(); ++k)
      if (!(in.splash[k - 1].id < in.splash[k].id))
        return bad("frame " + std::to_string(f) + ": splash ids are not strictly increasing");
    data.frames.push_back({in.outline, in.splash});
  }
  // What the runtime would refuse on loading is refused here, before anything is written.
  if (Status s = validate_asset_data(data); !s.ok()) return bad(s.message());
  return data;
}

}  // namespace breakwave::bake
