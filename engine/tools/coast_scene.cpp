// The coast scene (coast_scene.hpp).
#include "coast_scene.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave::tools {

namespace {

// An arc about (0, 0) from angle a0 to a1 [rad] in the world's (x, z) plane, walked so that
// its normal (the wave's travel) points at the centre: the lines converge like a bay's swell.
std::vector<std::array<float, 2>> arc(float radius, float a0, float a1) {
  std::vector<std::array<float, 2>> points;
  for (int i = 0; i <= 16; ++i) {
    const float a = a0 + (a1 - a0) * float(i) / 16;
    points.push_back({radius * std::cos(a), -radius * std::sin(a)});
  }
  return points;
}

}  // namespace

Result<CoastScene> make_coast_scene(std::shared_ptr<const Asset> asset, const WaveSettings& base,
                                    float radius) {
  CoastScene scene;
  const float span =
      float(base.lines) * base.line_spacing * base.world_scale;  // [m] along the coast
  const float angle = span / radius, gap = 0.02f * angle;
  for (int i = 0; i < 2; ++i) {
    WaveSettings s = base;
    s.seed = base.seed + uint64_t(i);
    Result<WaveInstancePtr> wave = WaveInstance::create(asset, s);
    if (!wave) return wave.status();
    WavePlacement place;
    const float a0 = -angle - gap + float(i) * (angle + 2 * gap);
    place.coast = arc(radius, a0, a0 + angle * 1.05f);
    place.taper = {0.1f * span, 0.25f * span};
    if (Status st = wave.value()->set_placement(place); !st.ok()) return st;
    scene.waves.push_back(std::move(wave).value());
  }
  scene.parts.resize(scene.waves.size());
  scene.still_water = scene.waves[0]->still_water_level();
  scene.bounds = scene.waves[0]->loop_bounds();
  for (const WaveInstancePtr& w : scene.waves)
    for (int a = 0; a < 3; ++a) {
      scene.bounds.lo[a] = std::min(scene.bounds.lo[a], w->loop_bounds().lo[a]);
      scene.bounds.hi[a] = std::max(scene.bounds.hi[a], w->loop_bounds().hi[a]);
    }
  const WorldBox first = scene.waves[0]->loop_bounds();
  scene.buoy_x = 0.5f * (first.lo[0] + first.hi[0]);
  scene.buoy_z = 0.5f * (first.lo[2] + first.hi[2]);
  scene.buoy_y = scene.still_water;
  return scene;
}

Status step_coast_scene(CoastScene& scene, double seconds, const View& view, FrameGeometry& out) {
  out.vertices.clear(), out.indices.clear(), out.sprites.clear();
  for (size_t i = 0; i < scene.waves.size(); ++i) {
    if (Status s = scene.waves[i]->advance(seconds); !s.ok()) return s;
    FrameGeometry& part = scene.parts[i];
    if (Status s = scene.waves[i]->build(view, part); !s.ok()) return s;
    const uint32_t base = uint32_t(out.vertices.size());
    out.vertices.insert(out.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (uint32_t k : part.indices) out.indices.push_back(base + k);
    out.sprites.insert(out.sprites.end(), part.sprites.begin(), part.sprites.end());
  }
  // The buoy: the highest water of the waves that cover its point, buoyancy and drag.
  float water = scene.still_water;
  for (const WaveInstancePtr& w : scene.waves) {
    bool on = false;
    const Result<float> h = w->water_height(scene.buoy_x, scene.buoy_z, &on);
    if (h.ok() && on && h.value() > water)
      water = h.value(), scene.buoy_up = w->surface_normal(scene.buoy_x, scene.buoy_z).value();
  }
  const float dt = float(seconds);
  scene.buoy_vy += (40.0f * (water - scene.buoy_y) - 6.0f * scene.buoy_vy) * dt;
  scene.buoy_y += scene.buoy_vy * dt;
  const float size = 0.02f * (scene.bounds.hi[1] - scene.bounds.lo[1] + 1.0f);
  for (const float mast : {0.0f, 1.5f}) {
    SpraySprite s{};
    s.x = scene.buoy_x + mast * size * scene.buoy_up[0];
    s.y = scene.buoy_y + mast * size * scene.buoy_up[1];
    s.z = scene.buoy_z + mast * size * scene.buoy_up[2];
    s.size = mast > 0 ? 0.4f * size : size;
    s.r = 1.0f, s.g = 0.35f, s.b = 0.05f, s.a = 1.0f;
    out.sprites.push_back(s);
  }
  return {};
}

}  // namespace breakwave::tools
