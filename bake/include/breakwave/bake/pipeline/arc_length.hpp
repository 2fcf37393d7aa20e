// An outline resampled at equal steps of normalised arc length: how two outlines with
// different vertex counts are matched point by point (the seam blend, the seam-jump measure).
#pragma once

#include <span>
#include <vector>

#include "breakwave/asset.hpp"

namespace breakwave::bake {

// `out` = `count` (>= 2) points on the polyline `in` at arc length u_m = m / (count - 1) of
// its total, m = 0 .. count - 1, linearly interpolated; the first and last are in's ends. An
// outline of one point, or of zero length, gives `count` copies of its first point; an
// empty one gives an empty `out`.
void resample_by_arc_length(std::span<const Vec2f> in, size_t count, std::vector<Vec2f>& out);

}  // namespace breakwave::bake
