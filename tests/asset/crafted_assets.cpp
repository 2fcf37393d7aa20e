#include "crafted_assets.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "asset_format.hpp"
#include "synthetic_asset.hpp"

namespace breakwave::test {

namespace af = asset_format;

std::vector<std::byte> encode_unchecked(const AssetData& d, double step) {
  Result<af::FrameSections> frames = af::encode_frames(d);
  if (!frames) return {};
  if (step != 0) {  // the f64 after frame_count, frames_per_chunk, chunk_count and the origin
    const uint64_t bits = std::bit_cast<uint64_t>(step);
    for (int b = 0; b < 8; ++b) frames->index[32 + size_t(b)] = std::byte(uint8_t(bits >> (8 * b)));
  }
  const af::SectionBlob sections[] = {
      {af::kKindMetadata, af::kSectionRequired, af::encode_metadata(d.meta)},
      {af::kKindGround, af::kSectionRequired, af::encode_ground(d.ground_profile)},
      {af::kKindFrameIndex, af::kSectionRequired, std::move(frames->index)},
      {af::kKindFrameData, af::kSectionRequired, std::move(frames->data)},
  };
  return af::encode_container(sections);
}

namespace {

AssetData one_frame(float length) {
  AssetData d;
  d.meta.scene_name = "crafted";
  d.meta.particle_spacing = 0.0128;  // quantization step 0.1 mm
  d.meta.frame_interval = 1.0 / 30;
  d.meta.domain_min = {0, 0};
  d.meta.domain_max = {length, 1};
  d.meta.loop_start = 0;
  d.meta.loop_end = 1;
  d.frames.resize(1);
  return d;
}

}  // namespace

AssetData zigzag_asset(uint32_t vertices) {
  AssetData d = one_frame(std::max(1.0f, 0.001f * float(vertices)));
  std::vector<Vec2f>& o = d.frames[0].outline;
  o.resize(vertices);
  for (uint32_t i = 0; i < vertices; ++i) o[i] = {0.001f * float(i), i % 2 ? 0.52f : 0.5f};
  return d;
}

AssetData dense_splash_asset(uint32_t vertices, uint32_t splash) {
  AssetData d = one_frame(1);
  std::vector<Vec2f>& o = d.frames[0].outline;
  o.resize(vertices);
  // Within 1 cm of (0.5, 0.5): a tight zigzag, all inside one foam radius of every particle.
  for (uint32_t i = 0; i < vertices; ++i)
    o[i] = {0.49f + 0.02f * float(i) / float(std::max(vertices, 1u)), i % 2 ? 0.505f : 0.495f};
  std::vector<SplashParticle>& s = d.frames[0].splash;
  s.resize(splash);
  for (uint32_t k = 0; k < splash; ++k)
    s[k] = {k, 0.49f + 0.0001f * float(k % 200), 0.5f + 0.0001f * float(k / 200 % 100), 0.5f, 1.0f};
  return d;
}

std::vector<CraftedFile> crafted_files() {
  std::vector<CraftedFile> out;
  const auto add = [&](std::string name, const AssetData& d, std::string refusal, double step = 0) {
    out.push_back({std::move(name), encode_unchecked(d, step), std::move(refusal)});
  };
  const AssetData small = make_small_asset();
  add("valid-small", small, "");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = INFINITY;
  const struct {
    const char* name;
    double AssetMetadata::*field;
    double value;
  } bad_numbers[] = {
      {"wavemaker_period", &AssetMetadata::wavemaker_period, nan},
      {"wavemaker_period", &AssetMetadata::wavemaker_period, -1},
      {"wave_height", &AssetMetadata::wave_height, nan},
      {"wave_height", &AssetMetadata::wave_height, -0.1},
      {"wave_height", &AssetMetadata::wave_height, inf},
      {"seam_error_max", &AssetMetadata::seam_error_max, nan},
      {"seam_error_rms", &AssetMetadata::seam_error_rms, -1},
      {"frame_motion_rms", &AssetMetadata::frame_motion_rms, inf},
      {"particle_spacing", &AssetMetadata::particle_spacing, -0.01},
      {"frame_interval", &AssetMetadata::frame_interval, nan},
      {"frame_interval", &AssetMetadata::frame_interval, -inf},
  };
  for (const auto& b : bad_numbers) {
    AssetData d = small;
    d.meta.*b.field = b.value;
    const std::string v = std::isnan(b.value) ? "nan"
                          : b.value == inf    ? "inf"
                          : b.value == -inf   ? "-inf"
                                              : "neg";
    add(std::string("meta-") + b.name + "-" + v, d, std::string("metadata.") + b.name);
  }
  AssetData d = small;
  d.meta.loop_start = 0;
  d.meta.loop_end = 4294967295u;  // the probe's case: 431 stored frames there
  add("meta-loop_end-max", d, "loop_end");
  d = small;
  d.meta.loop_end = d.meta.loop_start + uint32_t(d.frames.size()) - 1;
  add("meta-loop_end-short", d, "loop_end");
  d = small;
  d.meta.domain_min = {4, 0};
  add("meta-domain-inverted", d, "domain_min");
  d = small;
  d.meta.domain_max = {INFINITY, 1};
  add("meta-domain-inf", d, "domain_min");
  d = small;
  d.frames[1].outline[2].y = 1e5f;
  add("outline-far-outside-domain", d, "outline vertex 2");
  d = small;
  d.frames[0].splash[0].x = -1e5f;
  add("splash-far-outside-domain", d, "splash particle");
  add("step-1e22", small, "quantization step", 1e22);
  add("step-nan", small, "quantization step", nan);
  add("step-1e5", small, "decodes to", 1e5);  // in range, but the coordinates it gives are not
  // Loadable files whose contents make create expensive: WaveInstance::create's limits and
  // its O(n log n) foam and decimation decide.
  add("zigzag-10k", zigzag_asset(10000), "");
  add("zigzag-40k", zigzag_asset(40000), "");
  add("dense-splash-20k", dense_splash_asset(20000, 20000), "");
  d = one_frame(1);  // a tiny file: a million vertices and 1.3 million splash particles
  d.frames[0].outline.assign(1u << 20, Vec2f{0.5f, 0.5f});
  d.frames[0].splash.assign(5u << 18, SplashParticle{7, 0.5f, 0.5f, 0.5f, 1.0f, 0.0f});
  add("huge-counts", d, "");
  out.back().seed = false;  // decodes to 60 MB: too slow an input for the fuzzers
  return out;
}

}  // namespace breakwave::test
