// Landmarks of a wave asset and the hero camera presets.
#include "breakwave/engine/hero_views.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace breakwave::engine {

Overturn overturn_moment(const Asset& asset) {
  Overturn best;
  float highest = -1e30f;
  Overturn crest;
  for (size_t f = 0; f < asset.frame_count(); ++f) {
    const std::span<const Vec2f> outline = asset.frame(f).outline;
    float ahead = -1e30f, tip = 0.0f;  // the outline's farthest x so far, and where
    for (const Vec2f& p : outline) {
      if (p.x > ahead) {
        ahead = p.x;
        tip = p.x;
      }
      if (ahead - p.x > best.reach) best = {static_cast<uint32_t>(f), tip, ahead - p.x};
      if (p.y > highest) {
        highest = p.y;
        crest = {static_cast<uint32_t>(f), p.x, 0.0f};
      }
    }
  }
  return best.reach > 0.0f ? best : crest;
}

float offshore_edge(const Asset& asset) {
  float edge = -1e30f;
  for (size_t f = 0; f < asset.frame_count(); ++f) {
    const std::span<const Vec2f> outline = asset.frame(f).outline;
    if (!outline.empty()) edge = std::max(edge, outline.front().x);
  }
  return edge > -1e30f ? edge : 0.0f;
}

float run_up_edge(const Asset& asset) {
  float edge = -std::numeric_limits<float>::infinity();
  for (size_t f = 0; f < asset.frame_count(); ++f)
    for (const Vec2f& p : asset.frame(f).outline) edge = std::max(edge, p.x);
  return edge > -std::numeric_limits<float>::infinity() ? edge
                                                        : std::numeric_limits<float>::infinity();
}

float shoreline_x(const Asset& asset, float still) {
  const std::span<const Vec2f> g = asset.ground_profile();
  for (size_t i = 1; i < g.size(); ++i)
    if (g[i - 1].y < still && g[i].y >= still)
      return g[i - 1].x + (g[i].x - g[i - 1].x) * (still - g[i - 1].y) / (g[i].y - g[i - 1].y);
  return g.empty() ? 0.0f : g.back().x;
}

WaveLandmarks wave_landmarks(const Asset& asset, float scale, const FrameGeometry& whole) {
  WaveLandmarks w;
  (void)geometry_bounds(whole, w.lo, w.hi);  // the unit box when empty
  const auto still = static_cast<float>(asset.metadata().still_water_level);
  const auto height = static_cast<float>(asset.metadata().wave_height);
  w.still_water_y = still * scale;
  w.break_x = overturn_moment(asset).x * scale;
  w.wave_height = height > 0.0f ? height * scale : std::max(w.hi.y - w.still_water_y, 0.01f);
  const float shore = shoreline_x(asset, still);
  w.shore_x = shore * scale;
  // The highest ground a little up the beach: the eye stands above it. Only the baked ground
  // the water reaches counts: beyond the run-up the engine draws its own shore (ground_mesh).
  w.shore_y = w.still_water_y;
  const float run_up = run_up_edge(asset);
  w.run_up_x = run_up * scale;
  const float up_beach = std::min(shore + 1.5f * w.wave_height / scale, run_up);
  for (const Vec2f& p : asset.ground_profile())
    if (p.x <= up_beach) w.shore_y = std::max(w.shore_y, p.y * scale);
  return w;
}

GroundDesc world_ground(const Asset& asset, float scale, const WaveLandmarks& w) {
  GroundDesc ground{asset.ground_profile(), scale, w.lo.z, w.hi.z};
  ground.surroundings = true;
  ground.still_water_y = w.still_water_y;
  ground.ocean_inner_x = offshore_edge(asset) * scale;
  ground.wave_height = w.wave_height;
  ground.reach = 1000.0f * std::max(w.hi.x - w.lo.x, w.hi.z - w.lo.z);
  ground.run_up_x = w.run_up_x;
  return ground;
}

std::optional<HeroView> parse_hero_view(const std::string& name) {
  if (name == "overview") return HeroView::overview;
  if (name == "shore") return HeroView::shore;
  if (name == "crest") return HeroView::crest;
  if (name == "profile") return HeroView::profile;
  return std::nullopt;
}

const char* hero_view_names() { return "overview|shore|crest|profile"; }

OrbitCamera hero_camera(HeroView view, const WaveLandmarks& w) {
  OrbitCamera c = frame_bounds(w.lo, w.hi);
  const glm::vec3 size = w.hi - w.lo;
  const float mid_z = 0.5f * (w.lo.z + w.hi.z);
  const float h = std::max(w.wave_height, 1e-3f);
  switch (view) {
    case HeroView::overview:
      c.distance *= 0.7f;  // closer than the bounding sphere: the wave fills the view
      break;
    case HeroView::shore: {  // standing on the beach above the run-up, looking offshore past the
                             // break
      const glm::vec3 eye{w.shore_x + 1.5f * h, std::max(w.shore_y, w.still_water_y) + 1.3f * h,
                          mid_z + 0.12f * size.z};
      c.target = {w.break_x - 0.35f * size.x, w.still_water_y, mid_z - 0.05f * size.z};
      const glm::vec3 d = eye - c.target;
      c.distance = glm::length(d);
      c.yaw = std::atan2(d.x, d.z);
      c.pitch = std::asin(d.y / c.distance);
      break;
    }
    case HeroView::crest:  // low on the shore side of the break, looking along the crest
      c.target = {w.break_x, w.still_water_y + 0.6f * h, mid_z};
      c.yaw = 0.5f;
      c.pitch = 0.1f;
      c.distance = std::min(0.3f * size.z, 0.45f * size.x);
      break;
    case HeroView::profile:  // level with the water past the last line
      c.target = {w.break_x - 0.05f * size.x, w.still_water_y + 0.5f * h, w.hi.z};
      c.yaw = 0.0f;
      c.pitch = 0.05f;
      c.distance = 0.22f * size.x;
      break;
  }
  // The far plane well past the wave, so the ocean reaches (nearly) to the horizon.
  c.near_plane = std::max(0.01f * c.distance, 0.01f);
  c.far_plane = 400.0f * c.distance;
  return c;
}

}  // namespace breakwave::engine
