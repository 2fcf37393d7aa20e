// The belt defect of spray (sprites lined up in rows across the lines), measured on a wave
// instance's output; shared by the runtime's spray test and the beach validation.
//
// Sprites line up in rows across the lines ("belts") when neighbouring lines throw the same
// spray at the same places. Two measures over many frames, both 0 for spray with no line
// pattern and 1 for exact copies on every line:
//  A. slab correlation: sprites binned by z into slabs one line spacing wide (centred on the
//     lines) and by (x, y) into cells one sprite size wide; the Pearson correlation of the
//     cell counts of neighbouring slabs over all frames and cells, averaged over slab pairs.
//  B. z coherence: |mean of exp(2 pi i z / spacing)| over all sprites: how strongly the
//     sprites' z positions cluster at the line positions.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"

namespace breakwave::testing {

struct BeltMeasures {
  double slab_correlation = 0, z_coherence = 0;
  size_t sprites = 0;
};

inline BeltMeasures measure_belts(const std::shared_ptr<const Asset>& asset, const WaveSettings& s,
                                  int frames) {
  auto w = make_instance(asset, s);
  const float spacing = s.line_spacing * s.world_scale, cell = s.spray.size * s.world_scale;
  const uint32_t slabs = s.lines;
  std::vector<std::vector<float>> count(slabs);
  std::complex<double> phase = 0;
  size_t total = 0;
  FrameGeometry g;
  // Cells of the crest region: x, y bounded by the domain.
  const float x0 = asset->metadata().domain_min.x * s.world_scale,
              y0 = asset->metadata().domain_min.y * s.world_scale;
  const int nx = int((asset->metadata().domain_max.x * s.world_scale - x0) / cell) + 1;
  const int ny = int((asset->metadata().domain_max.y * s.world_scale - y0) / cell) + 1;
  std::vector<std::vector<float>> frame_count(slabs, std::vector<float>(size_t(nx) * size_t(ny)));
  for (int f = 0; f < frames; ++f) {
    w->advance(1.0 / 30);
    w->build(View{}, g);
    for (auto& c : frame_count) std::fill(c.begin(), c.end(), 0.0f);
    for (const SpraySprite& sp : g.sprites) {
      phase += std::polar(1.0, 2 * std::numbers::pi * double(sp.z) / double(spacing));
      ++total;
      const long k = std::lround(sp.z / spacing);
      const int ix = int((sp.x - x0) / cell), iy = int((sp.y - y0) / cell);
      if (k < 0 || k >= long(slabs) || ix < 0 || ix >= nx || iy < 0 || iy >= ny) continue;
      frame_count[size_t(k)][size_t(iy) * size_t(nx) + size_t(ix)] += 1;
    }
    // Only the cells some slab uses this frame, so empty sky does not dilute the measure.
    for (size_t c = 0; c < frame_count[0].size(); ++c) {
      bool any = false;
      for (uint32_t k = 0; k < slabs && !any; ++k) any = frame_count[k][c] > 0;
      if (any)
        for (uint32_t k = 0; k < slabs; ++k) count[k].push_back(frame_count[k][c]);
    }
  }
  BeltMeasures m;
  m.sprites = total;
  m.z_coherence = total ? std::abs(phase) / double(total) : 0;
  double sum = 0;
  int pairs = 0;
  for (uint32_t k = 0; k + 1 < slabs; ++k) {
    const std::vector<float>&a = count[k], &b = count[k + 1];
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= double(a.size());
    mb /= double(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i)
      sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma),
          sbb += (b[i] - mb) * (b[i] - mb);
    if (saa > 0 && sbb > 0) {
      sum += sab / std::sqrt(saa * sbb);
      ++pairs;
    }
  }
  m.slab_correlation = pairs ? sum / pairs : 0;
  return m;
}

// The bar of issue 14: both measures under 0.3 at 32 lines over 150 frames, with at least
// `min_sprites` sprites so the measures mean something. Prints the figures under `label`.
inline void expect_no_belts(const std::shared_ptr<const Asset>& asset, const char* label,
                            size_t min_sprites) {
  WaveSettings s = default_wave_settings();
  s.lines = 32;
  const BeltMeasures m = measure_belts(asset, s, 150);
  std::printf(
      "belt measures (%s, 32 lines, 150 frames, %zu sprites): slab correlation %.3f, "
      "z coherence %.3f\n",
      label, m.sprites, m.slab_correlation, m.z_coherence);
  EXPECT_GT(m.sprites, min_sprites);
  EXPECT_LT(m.slab_correlation, 0.3);
  EXPECT_LT(m.z_coherence, 0.3);
}

}  // namespace breakwave::testing
