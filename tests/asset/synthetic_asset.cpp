// Deterministic synthetic wave data (no <random>: its distributions differ between
// standard libraries, and the tests compare bytes).
#include "synthetic_asset.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Lcg {
  uint64_t s;
  double uniform() {  // [0, 1)
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

AssetMetadata flume_metadata(uint32_t frames) {
  AssetMetadata m;
  m.scene_name = "synthetic flume";
  m.particle_spacing = 0.005;
  m.frame_interval = 1.0 / 30.0;
  m.domain_min = {0.0f, 0.0f};
  m.domain_max = {3.0f, 0.6f};
  m.wavemaker_period = 1.2;
  m.wave_height = 0.12;
  m.still_water_level = 0.3;
  m.loop_start = 120;
  m.loop_end = 120 + frames;
  m.seam_error_max = 0.0021;
  m.seam_error_rms = 0.0007;
  m.frame_motion_rms = 0.004;
  m.bake_settings = "[scene]\nname = \"synthetic flume\"\nl0 = 0.005\n";
  m.tool_version = "breakwave-bake test";
  return m;
}

}  // namespace

AssetData make_synthetic_asset(const SyntheticAssetSpec& spec) {
  AssetData d;
  d.meta = flume_metadata(spec.frames);
  d.ground_profile = {{0.0f, 0.0f}, {1.5f, 0.0f}, {2.7f, 0.24f}, {3.0f, 0.3f}, {3.0f, 0.6f}};
  Lcg rng{spec.seed * 0x9E3779B97F4A7C15ull + 1};
  const double l0 = d.meta.particle_spacing;
  const double length = 3.0, depth = 0.3, amp = 0.06;
  d.frames.resize(spec.frames);
  for (uint32_t f = 0; f < spec.frames; ++f) {
    const double phase = 2 * kPi * f / std::max<uint32_t>(spec.frames, 1);
    AssetFrame& fr = d.frames[f];
    const uint32_t nv = spec.outline_vertices + (f % 7);
    fr.outline.resize(nv);
    for (uint32_t i = 0; i < nv; ++i) {
      const double s = double(i) / std::max<uint32_t>(nv - 1, 1);
      const double crest = 0.5 + 1.5 * std::fmod(phase / (2 * kPi) + 0.25, 1.0);
      const double near = std::exp(-std::pow((s * length - crest) / 0.15, 2));
      // The lip curls forward over the trough: x runs back and forth near the crest.
      const double x = s * length + 0.12 * near * std::sin(2 * kPi * (s * length - crest) / 0.3);
      const double y = depth + amp * std::cos(2 * kPi * s * 2 - phase) + 0.08 * near;
      fr.outline[i] = {float(x + (rng.uniform() - 0.5) * 0.2 * l0),
                       float(y + (rng.uniform() - 0.5) * 0.2 * l0)};
    }
    fr.splash.resize(spec.splash_particles);
    const double dt = d.meta.frame_interval;
    const uint32_t life = 16;  // frames a droplet flies before it rejoins the water
    for (uint32_t k = 0; k < spec.splash_particles; ++k) {
      SplashParticle& p = fr.splash[k];
      // Slot k flies a droplet for `life` frames, then a new one with a new id takes over.
      p.id = 5000 + k + spec.splash_particles * ((f + k) / life);
      const double age = dt * double((f + k) % life);
      const double vx = 1.2 + 0.3 * std::sin(double(p.id));
      const double vy = 2.0 + 0.5 * std::cos(double(p.id));
      p.x = float(1.8 + 0.004 * (p.id % 97) + vx * age);
      p.y = float(0.42 + vy * age - 4.905 * age * age);
      // n/n0 falls as the droplet leaves the water, with MPS-like neighbour-count noise.
      p.density_ratio = float(0.9 - 0.5 * age / (dt * life) + 0.04 * (rng.uniform() - 0.5));
      p.vx = float(vx);
      p.vy = float(vy - 9.81 * age);
    }
    std::sort(fr.splash.begin(), fr.splash.end(),
              [](const SplashParticle& a, const SplashParticle& b) { return a.id < b.id; });
  }
  return d;
}

AssetData make_small_asset() {
  AssetData d = make_synthetic_asset({.frames = 34, .outline_vertices = 5, .splash_particles = 2});
  d.meta.bake_settings = "l0 = 0.005\n";
  d.frames[3].outline.clear();  // an empty frame must survive too
  d.frames[3].splash.clear();
  return d;
}

}  // namespace breakwave::test
