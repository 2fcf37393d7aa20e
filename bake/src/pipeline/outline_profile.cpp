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
    if (a.x == b.x) {  // vertical: counts only where it stands on a sample
      const float u = (a.x - sampling.x0) * inv, f = std::round(u);
      if (std::abs(u - f) < 1e-3f && f >= 0 && f <= max_index) {
        const auto i = static_cast<size_t>(f);
        top[i] = std::max({top[i], a.y, b.y});
        low[i] = std::min({low[i], a.y, b.y});
      }
      continue;
    }
    const float lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
    // Samples in [lo_x, hi_x]; a shared vertex may be counted by both its segments, which
    // max/min do not mind, while recomputing x from the index could drop it to rounding.
    const float first = std::max(0.0f, std::ceil((lo_x - sampling.x0) * inv));
    const float last = std::min(max_index, std::floor((hi_x - sampling.x0) * inv));
    const float slope = (b.y - a.y) / (b.x - a.x);
    for (float f = first; f <= last; f += 1.0f) {
      const auto i = static_cast<size_t>(f);
      const float x = std::clamp(sampling.x0 + f * sampling.dx, lo_x, hi_x);
      const float y = a.y + slope * (x - a.x);
      top[i] = std::max(top[i], y);
      low[i] = std::min(low[i], y);
    }
  }
  // Samples no segment reached lie beyond the outline's extent.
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

ProfileDistance profile_distance(std::span<const float> top_a, std::span<const float> low_a,
                                 std::span<const float> top_b, std::span<const float> low_b,
                                 double w) {
  double sum = 0, worst = 0;
  for (size_t i = 0; i < top_a.size(); ++i) {
    const double dt = top_a[i] - top_b[i], dl = low_a[i] - low_b[i];
    sum += dt * dt + w * dl * dl;
    worst = std::max({worst, std::abs(dt), std::abs(dl)});
  }
  return {top_a.empty() ? 0.0 : sum / (static_cast<double>(top_a.size()) * (1 + w)), worst};
}

}  // namespace breakwave::bake
