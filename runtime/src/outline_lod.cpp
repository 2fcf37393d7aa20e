// Outline decimation for level of detail (Douglas & Peucker 1973), run once per stored frame.
#include <algorithm>
#include <bit>
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

// Douglas-Peucker costs O(n log n) when the splits are balanced but O(n^2) when each split
// peels off one vertex (a zigzag outline). Past a budget of 2^16 + 8 n log2 n point tests for
// one outline, the outline is decimated again in independent pieces of kPieceVertices, which
// bounds the rest at kPieceVertices / 2 tests a vertex. A balanced recursion needs about an
// eighth of the budget; an outline of up to 362 vertices (the synthetic beach's are ~300, what
// lod_error measures) needs at most n^2 / 2 < 2^16, so its result cannot change.
constexpr uint64_t kBudgetFixed = uint64_t(1) << 16;
constexpr uint64_t kBudgetPerVertexLog = 8;
constexpr uint32_t kPieceVertices = 64;

// Marks the points of in[first .. last] that Douglas-Peucker keeps (the ends are kept by the
// caller). Returns the point tests made, or stops (returning more than `budget`) once over it.
uint64_t douglas_peucker(std::span<const Vec2f> in, uint32_t first, uint32_t last, float tolerance,
                         uint64_t budget, std::vector<uint8_t>& keep,
                         std::vector<std::pair<uint32_t, uint32_t>>& stack) {
  uint64_t work = 0;
  stack.clear();
  stack.push_back({first, last});
  while (!stack.empty() && work <= budget) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    if (hi - lo < 2) continue;
    work += hi - lo - 1;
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
      const float e = t < 0   ? std::hypot(in[i].x - a.x, in[i].y - a.y)
                      : t > 1 ? std::hypot(in[i].x - b.x, in[i].y - b.y)
                              : d;
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push_back({lo, at});
      stack.push_back({at, hi});
    }
  }
  return work;
}

}  // namespace

uint64_t decimate_outline(std::span<const Vec2f> in, float tolerance, std::vector<uint8_t>& keep,
                          std::vector<std::pair<uint32_t, uint32_t>>& stack) {
  const uint32_t n = uint32_t(in.size());
  if (n <= 2 || !(tolerance > 0)) {
    keep.assign(n, 1);
    return 0;
  }
  keep.assign(n, 0);
  keep[0] = keep[n - 1] = 1;
  const uint64_t budget =
      kBudgetFixed + kBudgetPerVertexLog * uint64_t(n) * uint64_t(std::bit_width(n));
  uint64_t work = douglas_peucker(in, 0, n - 1, tolerance, budget, keep, stack);
  if (work <= budget) return work;
  // Over budget: every piece's ends kept, each piece decimated on its own (still within
  // `tolerance` of the outline everywhere; a few more vertices kept).
  keep.assign(n, 0);
  for (uint32_t first = 0; first < n - 1; first += kPieceVertices) {
    const uint32_t last = std::min(n - 1, first + kPieceVertices);
    keep[first] = keep[last] = 1;
    work += douglas_peucker(in, first, last, tolerance, UINT64_MAX, keep, stack);
  }
  return work;
}

}  // namespace breakwave
