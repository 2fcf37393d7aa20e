#include "synthetic_asset.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace breakwave::testing {

namespace {
constexpr float kLength = 6.0f, kBase = 0.5f, kHeight = 0.15f;

// Lip growth over the segment: zero, rising, curled, collapsing.
float lip_strength(float phase) {
  if (phase < 0.35f || phase > 0.85f) return 0.0f;
  return std::sin(std::numbers::pi_v<float> * (phase - 0.35f) / 0.5f);
}
}  // namespace

AssetData make_synthetic_asset_data(const SyntheticAssetSpec& spec) {
  AssetData d;
  d.meta.scene_name = "synthetic-beach";
  d.meta.particle_spacing = 0.01;
  d.meta.frame_interval = 1.0 / 30.0;
  d.meta.domain_min = {0, 0};
  d.meta.domain_max = {kLength, 1.0f};
  d.meta.wavemaker_period = 2.0;
  d.meta.wave_height = kHeight;
  d.meta.still_water_level = kBase;
  d.meta.loop_start = 100;
  d.meta.loop_end = 100 + spec.frames;
  d.meta.tool_version = "synthetic";
  d.ground_profile = {{0, 0}, {3, 0}, {kLength, 0.6f}};
  d.frames.resize(spec.frames);
  for (uint32_t f = 0; f < spec.frames; ++f) {
    AssetFrame& fr = d.frames[f];
    const float phase = float(f) / float(spec.frames);
    const float xc = 1.0f + 4.0f * phase;
    const float top = kBase + kHeight;
    const float lip = lip_strength(phase);
    const float dx = spec.vertex_spacing;
    for (float x = 0; x < xc; x += dx)  // back of the wave, up to the crest
      fr.outline.push_back({x, kBase + kHeight * std::exp(-((x - xc) / 0.5f) * ((x - xc) / 0.5f))});
    float face_x = xc, face_top = top;
    if (lip > 0.05f) {
      // The curl: forward over the top, down, and back underneath on a shrinking radius.
      const float R = 0.05f * lip;
      const uint32_t n = std::max<uint32_t>(4, uint32_t(float(spec.lip_vertices) * lip));
      fr.outline.push_back({xc, top});
      for (uint32_t i = 0; i <= n; ++i) {
        const float u = float(i) / float(n);
        const float th = std::numbers::pi_v<float> * (0.5f - 1.5f * u);
        const float r = R * (1.0f - 0.5f * u);
        fr.outline.push_back({xc + R + r * std::cos(th), top - R + r * std::sin(th)});
      }
      face_x = xc + 0.3f * R;  // the face beneath the lip
      face_top = top - 3.0f * R;
    }
    for (float x = face_x; x <= kLength; x += dx) {
      const float s = (x - face_x) / 0.25f;
      fr.outline.push_back({x, kBase + (face_top - kBase) * std::exp(-s * s)});
    }
    // Splash candidates near the crest; ids are stable along the segment.
    const uint32_t count =
        uint32_t(float(spec.max_splash) * (0.35f + 0.65f * std::max(lip, 0.3f * phase)));
    const uint32_t first = f / 2;
    for (uint32_t i = first; i < first + count; ++i) {
      const float a = float(i);
      SplashParticle p;
      p.id = i;
      p.x = xc + 0.15f * std::sin(a * 1.3f) + 0.1f * lip;
      p.y = top + 0.05f * std::cos(a * 1.7f) - 0.02f;
      const float fr1 = a * 0.618034f + float(f) * 0.013f;
      p.density_ratio = 0.7f + 0.3f * (fr1 - std::floor(fr1));
      const float fr2 = a * 0.371f;
      const float speed = 0.5f + 3.0f * (fr2 - std::floor(fr2));
      p.vx = 0.8f * speed;  // forward and up, as a thrown droplet
      p.vy = 0.6f * speed;
      fr.splash.push_back(p);
    }
  }
  return d;
}

std::shared_ptr<const Asset> make_synthetic_asset(const SyntheticAssetSpec& spec) {
  auto r = Asset::from_data(make_synthetic_asset_data(spec));
  return r ? r.value() : nullptr;
}

}  // namespace breakwave::testing
