// Taubin lambda/mu smoothing of an open polyline (G. Taubin, "A signal processing approach
// to fair surface design", SIGGRAPH 1995), used as the outline's first smoothing pass.
#include "breakwave/bake/pipeline/smoothing.hpp"

#include <algorithm>

namespace breakwave::bake {

namespace {

// One umbrella step: p_i += factor * ((p_{i-1} + p_{i+1}) / 2 - p_i), endpoints fixed.
void umbrella_step(std::span<Vec2f> p, float factor, std::span<Vec2f> old) {
  std::copy(p.begin(), p.end(), old.begin());
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const float mx = 0.5f * (old[i - 1].x + old[i + 1].x);
    const float my = 0.5f * (old[i - 1].y + old[i + 1].y);
    p[i].x += factor * (mx - old[i].x);
    p[i].y += factor * (my - old[i].y);
  }
}

}  // namespace

void taubin_smooth(std::span<Vec2f> points, const TaubinSettings& settings,
                   std::vector<Vec2f>& scratch) {
  if (points.size() < 3) return;
  scratch.resize(points.size());
  std::span<Vec2f> old(scratch);
  for (int it = 0; it < settings.iterations; ++it) {
    umbrella_step(points, settings.lambda, old);
    umbrella_step(points, settings.mu, old);
  }
}

}  // namespace breakwave::bake
