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

// The highest water of the waves that cover the buoy's point (a trough too: the buoy sinks
// into it), still water where none does; the normal there.
float water_at_buoy(CoastScene& scene) {
  bool covered = false;
  float water = scene.still_water;
  scene.buoy_up = {0, 1, 0};
  for (const WaveInstancePtr& w : scene.waves) {
    bool on = false;
    const Result<float> h = w->water_height(scene.buoy_x, scene.buoy_z, &on);
    if (!h.ok() || !on || (covered && h.value() <= water)) continue;
    const Result<std::array<float, 3>> n = w->surface_normal(scene.buoy_x, scene.buoy_z);
    if (!n.ok()) continue;
    covered = true;
    water = h.value(), scene.buoy_up = n.value();
  }
  return water;
}

}  // namespace

float coast_radius(const Asset& asset, float scale) {
  return 8.0f * std::max(asset.metadata().domain_max.x - asset.metadata().domain_min.x, 0.01f) *
         scale;
}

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
  scene.wave_height = float(asset->metadata().wave_height) * base.world_scale;
  if (!(scene.wave_height > 0.0f)) scene.wave_height = 1.0f;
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

Status advance_coast_scene(CoastScene& scene, double seconds) {
  for (const WaveInstancePtr& w : scene.waves)
    if (Status s = w->advance(seconds); !s.ok()) return s;
  // Buoyancy and drag per unit mass (semi-implicit Euler, stable at game frame steps).
  const float water = water_at_buoy(scene), dt = float(seconds);
  scene.buoy_vy += (40.0f * (water - scene.buoy_y) - 6.0f * scene.buoy_vy) * dt;
  scene.buoy_y += scene.buoy_vy * dt;
  return {};
}

Status seek_coast_scene(CoastScene& scene, double seconds) {
  for (const WaveInstancePtr& w : scene.waves)
    if (Status s = w->set_time(seconds); !s.ok()) return s;
  scene.buoy_y = water_at_buoy(scene);
  scene.buoy_vy = 0;
  return {};
}

Status build_coast_scene(CoastScene& scene, const View& view, FrameGeometry& out) {
  out.vertices.clear(), out.indices.clear(), out.sprites.clear();
  out.stats = {};
  for (size_t i = 0; i < scene.waves.size(); ++i) {
    FrameGeometry& part = scene.parts[i];
    if (Status s = scene.waves[i]->build(view, part); !s.ok()) return s;
    const uint32_t base = uint32_t(out.vertices.size());
    out.vertices.insert(out.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (uint32_t k : part.indices) out.indices.push_back(base + k);
    out.sprites.insert(out.sprites.end(), part.sprites.begin(), part.sprites.end());
    const FrameStats& p = part.stats;
    FrameStats& o = out.stats;
    o.lines_total += p.lines_total, o.lines_built += p.lines_built;
    o.triangles += p.triangles, o.vertices += p.vertices, o.sprites += p.sprites;
    o.advance_ms += p.advance_ms, o.tiling_ms += p.tiling_ms, o.smoothing_ms += p.smoothing_ms;
    o.normals_ms += p.normals_ms, o.spray_ms += p.spray_ms;
  }
  // A navigation buoy 1.2 wave heights across (1.8 m on a 1.5 m breaker: a few pixels from
  // the opening view), its mast top 1.5 body sizes up along the normal.
  const float size = 1.2f * scene.wave_height;
  for (const float mast : {0.0f, 1.5f}) {
    SpraySprite s{};
    const float up = mast * size, lift = 0.3f * size;  // the body floats half out of the water
    s.x = scene.buoy_x + up * scene.buoy_up[0];
    s.y = scene.buoy_y + lift + up * scene.buoy_up[1];
    s.z = scene.buoy_z + up * scene.buoy_up[2];
    s.size = mast > 0 ? 0.4f * size : size;
    s.r = 1.0f, s.g = 0.35f, s.b = 0.05f, s.a = 1.0f;
    out.sprites.push_back(s);
  }
  out.stats.sprites += uint32_t(kBuoySprites);
  return {};
}

Status set_coast_lod(CoastScene& scene, const LodSettings& lod) {
  for (const WaveInstancePtr& w : scene.waves)
    if (Status s = w->set_lod(lod); !s.ok()) return s;
  return {};
}

}  // namespace breakwave::tools
