// Asset construction and validation of the in-memory form.
#include "breakwave/asset.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave {

namespace {

bool finite(Vec2f p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

Status validate_asset_data(const AssetData& d) {
  const auto bad = [](std::string what) { return Status(StatusCode::corrupt_data, std::move(what)); };
  if (d.frames.empty()) return bad("asset has no frames");
  if (!(d.meta.frame_interval > 0) || !std::isfinite(d.meta.frame_interval))
    return bad("metadata.frame_interval must be a positive number");
  if (!(d.meta.particle_spacing >= 0) || !std::isfinite(d.meta.particle_spacing))
    return bad("metadata.particle_spacing must be a finite number >= 0");
  if (!std::isfinite(d.meta.still_water_level))
    return bad("metadata.still_water_level must be a finite number");
  if (d.meta.loop_end < d.meta.loop_start)
    return bad("metadata.loop_end (" + std::to_string(d.meta.loop_end) + ") is before loop_start (" +
               std::to_string(d.meta.loop_start) + ")");
  if (!finite(d.meta.domain_min) || !finite(d.meta.domain_max) ||
      d.meta.domain_min.x > d.meta.domain_max.x || d.meta.domain_min.y > d.meta.domain_max.y)
    return bad("metadata.domain_min must be finite and not above domain_max");
  for (Vec2f p : d.ground_profile)
    if (!finite(p)) return bad("ground profile has a non-finite point");
  for (size_t i = 0; i < d.frames.size(); ++i) {
    for (Vec2f p : d.frames[i].outline)
      if (!finite(p)) return bad("frame " + std::to_string(i) + ": outline has a non-finite point");
    for (const SplashParticle& s : d.frames[i].splash)
      if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.density_ratio) ||
          !std::isfinite(s.vx) || !std::isfinite(s.vy))
        return bad("frame " + std::to_string(i) + ": splash particle " + std::to_string(s.id) +
                   " has a non-finite value");
  }
  return {};
}

Asset::Asset(AssetData data) : data_(std::move(data)) {
  for (const AssetFrame& f : data_.frames) {
    max_outline_ = std::max(max_outline_, f.outline.size());
    max_splash_ = std::max(max_splash_, f.splash.size());
  }
}

Result<std::shared_ptr<const Asset>> Asset::from_data(AssetData data) {
  if (Status s = validate_asset_data(data); !s.ok()) return s;
  try {
    return std::shared_ptr<const Asset>(new Asset(std::move(data)));
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory creating asset");
  }
}

}  // namespace breakwave
