// Asset construction and validation of the in-memory form.
#include "breakwave/asset.hpp"

#include <algorithm>
#include <cmath>

#include "asset_format.hpp"

namespace breakwave {

namespace {

using asset_format::number_text;

bool finite(Vec2f p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The box every stored point must lie in: the domain grown by its margin on every side.
struct PointBounds {
  double x0, y0, x1, y1, margin;
  bool contains(Vec2f p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  std::string describe() const {
    return "the domain grown by its margin of " + number_text(margin) + " m, [" + number_text(x0) +
           ", " + number_text(x1) + "] x [" + number_text(y0) + ", " + number_text(y1) + "]";
  }
};

PointBounds point_bounds(const AssetMetadata& m) {
  const double margin = asset_point_margin(m);
  return {m.domain_min.x - margin, m.domain_min.y - margin, m.domain_max.x + margin,
          m.domain_max.y + margin, margin};
}

}  // namespace

double asset_point_margin(const AssetMetadata& m) {
  return std::max(
      {1.0, double(m.domain_max.x) - m.domain_min.x, double(m.domain_max.y) - m.domain_min.y});
}

Status validate_asset_data(const AssetData& d) {
  const auto bad = [](std::string what) {
    return Status(StatusCode::corrupt_data, std::move(what));
  };
  const AssetMetadata& m = d.meta;
  if (d.frames.empty()) return bad("asset has no frames");
  if (!(m.frame_interval > 0) || !std::isfinite(m.frame_interval))
    return bad("metadata.frame_interval (" + number_text(m.frame_interval) +
               ") must be a positive number");
  // Quantities that are lengths or times and may be 0 (no wavemaker, no measurement).
  const std::pair<const char*, double> non_negative[] = {
      {"particle_spacing", m.particle_spacing}, {"wavemaker_period", m.wavemaker_period},
      {"wave_height", m.wave_height},           {"seam_error_max", m.seam_error_max},
      {"seam_error_rms", m.seam_error_rms},     {"frame_motion_rms", m.frame_motion_rms}};
  for (auto [name, v] : non_negative)
    if (!(v >= 0) || !std::isfinite(v))
      return bad(std::string("metadata.") + name + " (" + number_text(v) +
                 ") must be a finite number >= 0");
  // The bake stores exactly the recorded frames [loop_start, loop_end).
  if (!std::isfinite(m.still_water_level))
    return bad("metadata.still_water_level (" + number_text(m.still_water_level) +
               ") must be a finite number");
  if (m.loop_end < m.loop_start || m.loop_end - m.loop_start != d.frames.size())
    return bad("metadata.loop_start (" + std::to_string(m.loop_start) + ") and loop_end (" +
               std::to_string(m.loop_end) + ") must span exactly the " +
               std::to_string(d.frames.size()) +
               " stored frames (loop_end - loop_start = frame count)");
  if (!finite(m.domain_min) || !finite(m.domain_max) || m.domain_min.x > m.domain_max.x ||
      m.domain_min.y > m.domain_max.y)
    return bad("metadata.domain_min must be finite and not above domain_max");
  for (Vec2f p : {m.domain_min, m.domain_max})
    if (!(std::abs(p.x) <= kMaxAssetCoordinate && std::abs(p.y) <= kMaxAssetCoordinate))
      return bad("metadata.domain_min/domain_max must lie within +-" +
                 number_text(kMaxAssetCoordinate) + " m");
  const PointBounds box = point_bounds(m);
  const auto where = [](Vec2f p) {
    return " (" + number_text(p.x) + ", " + number_text(p.y) + ")";
  };
  for (size_t k = 0; k < d.ground_profile.size(); ++k) {
    const Vec2f p = d.ground_profile[k];
    if (!finite(p)) return bad("ground profile point " + std::to_string(k) + " is not finite");
    if (!box.contains(p))
      return bad("ground profile point " + std::to_string(k) + where(p) + " lies outside " +
                 box.describe());
  }
  for (size_t i = 0; i < d.frames.size(); ++i) {
    const std::string frame = "frame " + std::to_string(i) + ": ";
    const std::vector<Vec2f>& outline = d.frames[i].outline;
    for (size_t k = 0; k < outline.size(); ++k) {
      if (!finite(outline[k])) return bad(frame + "outline has a non-finite point");
      if (!box.contains(outline[k]))
        return bad(frame + "outline vertex " + std::to_string(k) + where(outline[k]) +
                   " lies outside " + box.describe());
    }
    for (const SplashParticle& s : d.frames[i].splash) {
      if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.density_ratio) ||
          !std::isfinite(s.vx) || !std::isfinite(s.vy))
        return bad(frame + "splash particle " + std::to_string(s.id) + " has a non-finite value");
      if (!box.contains({s.x, s.y}))
        return bad(frame + "splash particle " + std::to_string(s.id) + where({s.x, s.y}) +
                   " lies outside " + box.describe());
    }
  }
  return {};
}

Asset::Asset(AssetData data) : data_(std::move(data)) {
  for (const AssetFrame& f : data_.frames) {
    max_outline_ = std::max(max_outline_, f.outline.size());
    max_splash_ = std::max(max_splash_, f.splash.size());
    total_outline_ += f.outline.size();
    total_splash_ += f.splash.size();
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
