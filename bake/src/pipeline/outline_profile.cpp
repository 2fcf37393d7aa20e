// Sampling an outline's highest and lowest crossing at fixed x.
#include "breakwave/bake/pipeline/outline_profile.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave::bake {

void sample_profile(std::span<const Vec2f> outline, ProfileSampling sampling, std::span<float> top,
                    std::span<float> low) {
  const size_t n = std::min(top.size(), low.size());
  std::fill(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(n), -INFINITY);
  std::fill(low.begin(), low.begin() + static_cast<std::ptrdiff_t>(n), INFINITY);
  if (outline.empty() || n == 0 || !(sampling.dx > 0)) {
    std::fill(top.begin(), top.end(), 0.0f);
    std::fill(low.begin(), low.end(), 0.0f);
    return;
  }
  const float inv = 1.0f / sampling.dx;
  const auto max_index = static_cast<float>(n - 1);
  for (size_t k = 0; k + 1 < outline.size(); ++k) {
    const Vec2f a = outline[k], b = outline[k + 1];
    if (a.x == b.x) continue;  // vertical: its ends are covered by the neighbouring segments
    const float lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
    // Samples in [lo_x, hi_x): half-open so a shared vertex is counted once.
    const float first = std::max(0.0f, std::ceil((lo_x - sampling.x0) * inv));
    const float last = std::min(max_index, std::ceil((hi_x - sampling.x0) * inv) - 1);
    const float slope = (b.y - a.y) / (b.x - a.x);
    for (float f = first; f <= last; f += 1.0f) {
      const auto i = static_cast<size_t>(f);
      const float x = sampling.x0 + f * sampling.dx;
      if (x < lo_x || x >= hi_x) continue;  // rounding at the ends
      const float y = a.y + slope * (x - a.x);
      top[i] = std::max(top[i], y);
      low[i] = std::min(low[i], y);
    }
  }
  // Samples no segment reached lie beyond the outline's extent (or at its last x).
  float x_min = outline.front().x, x_max = outline.front().x;
  Vec2f left = outline.front(), right = outline.front();
  for (const Vec2f& p : outline) {
    if (p.x < x_min) x_min = p.x, left = p;
    if (p.x > x_max) x_max = p.x, right = p;
  }
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(top[i])) continue;
    const float x = sampling.x0 + static_cast<float>(i) * sampling.dx;
    const float y = (x - x_min) < (x_max - x) ? left.y : right.y;
    top[i] = low[i] = y;
  }
}

}  // namespace breakwave::bake
