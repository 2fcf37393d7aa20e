// Outline decimation for level of detail (Douglas & Peucker 1973), run once per stored frame.
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

void decimate_outline(std::span<const Vec2f> in, float tolerance, std::vector<uint8_t>& keep,
                      std::vector<std::pair<uint32_t, uint32_t>>& stack) {
  const uint32_t n = uint32_t(in.size());
  keep.assign(n, tolerance > 0 ? 0 : 1);
  if (n <= 2 || !(tolerance > 0)) {
    keep.assign(n, 1);
    return;
  }
  keep[0] = keep[n - 1] = 1;
  stack.clear();
  stack.push_back({0, n - 1});
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    if (hi - lo < 2) continue;
    const Vec2f a = in[lo], b = in[hi];
    const float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    float worst = -1;
    uint32_t at = lo;
    for (uint32_t i = lo + 1; i < hi; ++i) {
      // Distance to the segment's line, or to the point a when the segment is degenerate.
      const float d = len > 0 ? std::abs((in[i].x - a.x) * dy - (in[i].y - a.y) * dx) / len
                              : std::hypot(in[i].x - a.x, in[i].y - a.y);
      // Overturning outlines fold back past the chord's ends: use the distance to the segment.
      const float t = len > 0 ? ((in[i].x - a.x) * dx + (in[i].y - a.y) * dy) / (len * len) : 0.0f;
      const float e = t < 0 ? std::hypot(in[i].x - a.x, in[i].y - a.y)
                      : t > 1 ? std::hypot(in[i].x - b.x, in[i].y - b.y) : d;
      if (e > worst) { worst = e; at = i; }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push_back({lo, at});
      stack.push_back({at, hi});
    }
  }
}

}  // namespace breakwave
