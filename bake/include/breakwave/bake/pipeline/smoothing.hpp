// First smoothing pass on an outline (the seed paper's section 3.3), without shrinking.
#pragma once

#include <span>
#include <vector>

#include "breakwave/asset.hpp"

namespace breakwave::bake {

struct TaubinSettings {
  int iterations = 4;      // lambda/mu pairs
  float lambda = 0.5f;     // shrinking step, 0 < lambda < 1
  float mu = -0.53f;       // inflating step, mu < -lambda (Taubin 1995: k_PB = 1/lambda + 1/mu ~ 0.11)
};

// Taubin lambda/mu smoothing of an open polyline in place: each step moves every interior
// vertex by factor * (mean of its two neighbours - itself); alternating lambda and mu
// removes the staircase of the grid without the shrinking plain Laplacian smoothing has.
// Endpoints stay pinned. `scratch` is working memory, reused across calls.
void taubin_smooth(std::span<Vec2f> points, const TaubinSettings& settings,
                   std::vector<Vec2f>& scratch);

}  // namespace breakwave::bake
