// A procedural stand-in for the runtime's output: a travelling crest with foam and spray.
#include "breakwave/engine/synthetic_wave.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave::engine {
namespace {

constexpr float kPi = 3.14159265358979f;

// splitmix64: a reproducible stream of numbers from the seed, independent of the platform.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
float unit(uint64_t seed, uint64_t i, uint64_t channel) {
  return static_cast<float>(mix(seed ^ mix(i * 8 + channel)) >> 40) /
         static_cast<float>(1ull << 24);
}

// The still-water shoreline: where the beach slope crosses y = 0.
float shore_x(const SyntheticWave& w) {
  const float toe = w.x_min + 0.6f * (w.x_max - w.x_min);
  return toe + 0.8f * (w.x_max - toe);
}

struct Crest {
  float position;  // x of the crest [m]
  float width;     // half-width behind the crest [m]
};

Crest crest_at(const SyntheticWave& w, float z, double t) {
  const float travel = 0.4f * (shore_x(w) - w.x_min);
  const double phase = std::fmod(static_cast<double>(w.speed) * t, static_cast<double>(travel));
  const float sway = 0.04f * (w.x_max - w.x_min) *
                     std::sin(2.0f * kPi * 1.5f * (z - w.z_min) / (w.z_max - w.z_min));
  return {w.x_min + 0.25f * (shore_x(w) - w.x_min) + static_cast<float>(phase) + sway,
          0.12f * (w.x_max - w.x_min)};
}

// Height above still water: a crest with a gentle back and a steep front (sech^2 shapes).
float height(const SyntheticWave& w, float x, float z, double t) {
  const Crest c = crest_at(w, z, t);
  const float u = x - c.position;
  const float s = u < 0.0f ? u / c.width : u / (0.3f * c.width);
  const float sech = 1.0f / std::cosh(s);
  return w.height * sech * sech + 0.004f * std::sin(31.0f * x + 17.0f * z);
}

}  // namespace

void make_synthetic_frame(const SyntheticWave& w, double t, FrameGeometry& out) {
  const uint32_t n = std::max(w.lines, 2u), m = std::max(w.samples, 2u);
  const float x_end = shore_x(w);
  const float dx = (x_end - w.x_min) / static_cast<float>(m - 1);
  const float dz = (w.z_max - w.z_min) / static_cast<float>(n - 1);
  out.vertices.resize(static_cast<size_t>(n) * m);
  for (uint32_t k = 0; k < n; ++k) {
    const float z = w.z_min + dz * static_cast<float>(k);
    for (uint32_t i = 0; i < m; ++i) {
      const float x = w.x_min + dx * static_cast<float>(i);
      const float y = height(w, x, z, t);
      const float e = 1e-3f;  // central differences for the normal
      const float gx = (height(w, x + e, z, t) - height(w, x - e, z, t)) / (2.0f * e);
      const float gz = (height(w, x, z + e, t) - height(w, x, z - e, t)) / (2.0f * e);
      const float len = std::sqrt(gx * gx + 1.0f + gz * gz);
      const float foam = std::clamp((std::abs(gx) - 0.35f) * 2.5f, 0.0f, 1.0f);
      out.vertices[static_cast<size_t>(k) * m + i] = {x,          y,         z,   -gx / len,
                                                      1.0f / len, -gz / len, foam};
    }
  }
  // Two triangles per grid cell, counter-clockwise seen from above (+y).
  out.indices.resize(static_cast<size_t>(n - 1) * (m - 1) * 6);
  size_t q = 0;
  for (uint32_t k = 0; k + 1 < n; ++k)
    for (uint32_t i = 0; i + 1 < m; ++i) {
      const uint32_t a = k * m + i, b = a + 1, c = a + m, d = c + 1;
      for (uint32_t v : {a, c, b, b, c, d}) out.indices[q++] = v;
    }
  // Spray thrown off the front of the crest.
  out.sprites.resize(w.sprites);
  for (uint32_t s = 0; s < w.sprites; ++s) {
    const float z = w.z_min + (w.z_max - w.z_min) * unit(w.seed, s, 0);
    const Crest c = crest_at(w, z, t);
    const float ahead = 0.4f * c.width * unit(w.seed, s, 1);
    const float rise = w.height * (0.9f + 0.6f * unit(w.seed, s, 2) - ahead / c.width);
    const float size = 0.01f + 0.02f * unit(w.seed, s, 3);
    out.sprites[s] = {
        c.position + ahead, rise, z, size, 1.0f, 1.0f, 1.0f, 0.35f + 0.4f * unit(w.seed, s, 4)};
  }
  out.stats = {};
  out.stats.lines_total = n;
  out.stats.lines_built = n;
  out.stats.vertices = static_cast<uint32_t>(out.vertices.size());
  out.stats.triangles = static_cast<uint32_t>(out.indices.size() / 3);
  out.stats.sprites = w.sprites;
}

AssetData synthetic_asset(const SyntheticWave& w, uint32_t frames, uint32_t samples) {
  frames = std::max(frames, 2u);
  samples = std::max(samples, 2u);
  AssetData data;
  const double interval = 1.0 / 30.0;
  const float x_end = shore_x(w);
  const float wavelength = 0.5f * (x_end - w.x_min);
  data.meta.scene_name = "synthetic";
  data.meta.particle_spacing = 0.01;
  data.meta.frame_interval = interval;
  data.meta.domain_min = {w.x_min, -w.depth};
  data.meta.domain_max = {w.x_max, w.height + 0.1f};
  data.meta.wavemaker_period = interval * frames;
  data.meta.wave_height = w.height;
  data.meta.loop_start = 0;
  data.meta.loop_end = frames;
  data.meta.tool_version = "breakwave-engine synthetic";
  data.ground_profile = synthetic_ground_profile(w);
  data.frames.resize(frames);
  for (uint32_t f = 0; f < frames; ++f) {
    // One wavelength of travel per segment: the last frame leads back into the first.
    const float phase = static_cast<float>(f) / static_cast<float>(frames);
    AssetFrame& frame = data.frames[f];
    frame.outline.resize(samples);
    for (uint32_t i = 0; i < samples; ++i) {
      const float x =
          w.x_min + (x_end - w.x_min) * static_cast<float>(i) / static_cast<float>(samples - 1);
      const float u = 0.5f + 0.5f * std::cos(2.0f * kPi * ((x - w.x_min) / wavelength - phase));
      frame.outline[i] = {x, w.height * (u * u * u * u - 0.25f)};  // steep crests, flat troughs
    }
    // Splash candidates thrown off the front of each crest (two crests in view), ids stable
    // per slot. Each slot's n/n0 falls from 1.0 to 0.6 once per segment (at its own phase)
    // and its speed is well above the runtime's min_speed, so every line's threshold in
    // [0.8, 0.95] is crossed between two stored frames once per segment: real spray births
    // under the stateless spray rules, not candidates that are never born.
    for (uint32_t crest = 0; crest < 2; ++crest) {
      const float cx = w.x_min + wavelength * (static_cast<float>(crest) + phase);
      for (uint32_t j = 0; j < 12; ++j) {
        const uint32_t slot = crest * 12 + j;
        const float jitter = unit(w.seed, slot, 5);
        const float age = std::fmod(phase + unit(w.seed, slot, 6), 1.0f);  // 0 .. 1
        frame.splash.push_back({slot, cx + 0.02f * static_cast<float>(j % 4),
                                w.height * (0.7f + 0.2f * jitter), 1.0f - 0.4f * age,
                                1.0f + 1.5f * jitter, 0.6f + 0.8f * unit(w.seed, slot, 7)});
      }
    }
  }
  return data;
}

std::vector<Vec2f> synthetic_ground_profile(const SyntheticWave& w) {
  const float toe = w.x_min + 0.6f * (w.x_max - w.x_min);
  // Past the shoreline the slope rises to a quarter of the depth above still water.
  return {{w.x_min - 0.5f, -w.depth},
          {toe, -w.depth},
          {w.x_max, 0.25f * w.depth},
          {w.x_max + 0.5f, 0.25f * w.depth}};
}

}  // namespace breakwave::engine
