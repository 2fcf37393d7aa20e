// An outline sampled at fixed x: how the loop finder and the jitter measurement compare
// outlines that have different vertex counts and may overturn.
#pragma once

#include <span>

#include "breakwave/asset.hpp"

namespace breakwave::bake {

// Uniform samples x_i = x0 + i * dx, i < top.size().
struct ProfileSampling {
  float x0 = 0;
  float dx = 0;
};

// For each sample x_i: top[i] = the highest crossing of the outline with the vertical line
// at x_i, low[i] = the lowest. They differ only where the outline overturns (crest over
// trough), so comparing both captures the overturning parts. Samples beyond the outline's
// x extent take the height of its leftmost or rightmost point, whichever is nearer. An empty
// outline gives zeros. `top` and `low` have the same size.
void sample_profile(std::span<const Vec2f> outline, ProfileSampling sampling, std::span<float> top,
                    std::span<float> low);

// How far apart two sampled outlines are (all four spans of one size): mean_square is
// mean_i [(top_a - top_b)^2 + w (low_a - low_b)^2] / (1 + w), the D^2 of loop_finder.hpp;
// max_abs the largest |top| or |low| difference.
struct ProfileDistance {
  double mean_square = 0;
  double max_abs = 0;
};
ProfileDistance profile_distance(std::span<const float> top_a, std::span<const float> low_a,
                                 std::span<const float> top_b, std::span<const float> low_b,
                                 double w);

}  // namespace breakwave::bake
