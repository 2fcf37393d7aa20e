// Strip tiling between adjacent outlines: F = 1 partition, Ekoule weights, eq. (12).
#include "tiling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace breakwave {

void TilingScratch::reserve(size_t n) {
  n = std::max<size_t>(n, 4);
  if (bound.size() >= n) return;
  bound.resize(n);
  clean_a.resize(n);
  clean_b.resize(n);
  cuts.resize(2 * n + 2);
  weight_a.resize(n);
  weight_b.resize(n);
  projected.resize(n);
  order.resize(n);
  hull.resize(n + 2);
  kept.resize(10 * n + 10);  // kept lists of the recursion path (depth limit below)
  on_hull.resize(n);
}

struct TilingWork {
  TilingScratch& s;

  static float cross(Vec2f o, Vec2f a, Vec2f b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  }
  static float dist2(Vec2f a, Vec2f b) {
    const float dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy;
  }

  // Vertices i where the vertical line x = p[i].x meets the outline only at i:
  // every earlier vertex lies left of it and every later one right (prefix max <= x <= suffix min).
  uint32_t clean_vertices(std::span<const Vec2f> p, std::vector<uint32_t>& out) {
    const size_t n = p.size();
    float m = std::numeric_limits<float>::infinity();
    for (size_t i = n; i-- > 0;) {
      s.bound[i] = m;
      m = std::min(m, p[i].x);
    }
    uint32_t count = 0;
    float prefix = -std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < n; ++i) {
      if (prefix <= p[i].x && p[i].x <= s.bound[i]) out[count++] = uint32_t(i);
      prefix = std::max(prefix, p[i].x);
    }
    return count;
  }

  // Marks the vertices of p[lo..hi] on its upper convex hull (Andrew's monotone chain), collinear
  // points included. An outline has water on one side, so its hull in Ekoule's sense is that
  // of the water body below it: the upper hull, which bridges air pockets and curled lips.
  void mark_hull(std::span<const Vec2f> p, uint32_t lo, uint32_t hi) {
    const uint32_t n = hi - lo + 1;
    uint32_t* order = s.order.data();
    for (uint32_t i = 0; i < n; ++i) order[i] = lo + i;
    std::sort(order, order + n, [&](uint32_t a, uint32_t b) {
      return p[a].x < p[b].x ||
             (p[a].x == p[b].x && (p[a].y < p[b].y || (p[a].y == p[b].y && a < b)));
    });
    uint32_t* h = s.hull.data();
    uint32_t k = 0;
    for (uint32_t i = 0; i < n; ++i) {  // left to right, keeping clockwise (right) turns
      while (k >= 2 && cross(p[h[k - 2]], p[h[k - 1]], p[order[i]]) > 0) --k;
      h[k++] = order[i];
    }
    for (uint32_t i = lo; i <= hi; ++i) s.on_hull[i] = 0;
    for (uint32_t i = 0; i < k; ++i) s.on_hull[h[i]] = 1;
  }

  // Projects p[lo+1 .. hi-1] onto the segment p'[lo] p'[hi], keeping their order.
  void project_onto(uint32_t lo, uint32_t hi) {
    Vec2f* q = s.projected.data();
    const Vec2f u = q[lo], v = q[hi];
    const float dx = v.x - u.x, dy = v.y - u.y, len2 = dx * dx + dy * dy;
    float prev = 0;
    for (uint32_t i = lo + 1; i < hi; ++i) {
      float t = len2 > 0 ? ((q[i].x - u.x) * dx + (q[i].y - u.y) * dy) / len2 : 0.0f;
      t = std::clamp(t, prev, 1.0f);
      prev = t;
      q[i] = {u.x + t * dx, u.y + t * dy};
    }
  }

  // Ekoule et al.: p'[lo..hi] for the chain p[lo..hi] with fixed ends. Hull vertices stay;
  // each concave section between two kept vertices is first flattened onto its own hull
  // (recursively), then projected onto the hull edge that spans it.
  void hull_project(std::span<const Vec2f> p, uint32_t lo, uint32_t hi, uint32_t depth,
                    uint32_t pool) {
    Vec2f* q = s.projected.data();
    for (uint32_t i = lo; i <= hi; ++i) q[i] = p[i];
    if (hi - lo < 3 || depth > 8) {
      if (hi - lo >= 2 && depth > 8) project_onto(lo, hi);
      return;  // three points are always their own hull
    }
    mark_hull(p, lo, hi);
    uint32_t* kept = s.kept.data() + pool;
    uint32_t count = 0;
    kept[count++] = lo;
    for (uint32_t i = lo + 1; i < hi; ++i)
      if (s.on_hull[i]) kept[count++] = i;
    kept[count++] = hi;
    if (count == 2) {  // no interior hull vertex: all interior points lie on the chord side
      project_onto(lo, hi);
      return;
    }
    for (uint32_t c = 0; c + 1 < count; ++c) {
      const uint32_t u = kept[c], v = kept[c + 1];
      if (v - u < 2) continue;
      hull_project(p, u, v, depth + 1, pool + count);
      project_onto(u, v);
    }
  }

  void weights(std::span<const Vec2f> p, TilingWeights mode, float* w) {
    const uint32_t m = uint32_t(p.size() - 1);
    w[0] = 0;
    if (m == 0) return;
    std::span<const Vec2f> q = p;
    if (mode == TilingWeights::ekoule && m >= 3) {
      hull_project(p, 0, m, 0, 0);
      q = std::span<const Vec2f>(s.projected.data(), p.size());
    }
    double total = 0;
    for (uint32_t i = 0; i < m; ++i) {
      total += std::sqrt(double(dist2(q[i], q[i + 1])));
      w[i + 1] = float(total);
    }
    if (!(total > 0)) {  // all points coincide: fall back to equal steps
      for (uint32_t i = 0; i <= m; ++i) w[i] = float(i) / float(m);
      return;
    }
    const float inv = float(1.0 / total);
    for (uint32_t i = 1; i < m; ++i) w[i] *= inv;
    w[m] = 1.0f;
  }

  // Tiles one segment pair a[a0..a1] x b[b0..b1] by eq. (12).
  void tile_segment(std::span<const Vec2f> a, std::span<const Vec2f> b, CrossEdge from,
                    CrossEdge to, uint32_t base_a, uint32_t base_b, TilingWeights mode,
                    uint32_t*& tri, CrossEdge*& edge) {
    const uint32_t ma = to.a - from.a, mb = to.b - from.b;
    const float* wa = s.weight_a.data();
    const float* wb = s.weight_b.data();
    const bool need_weights = ma > 0 && mb > 0 && (ma > 1 || mb > 1);
    if (need_weights) {
      weights(a.subspan(from.a, ma + 1), mode, s.weight_a.data());
      weights(b.subspan(from.b, mb + 1), mode, s.weight_b.data());
    }
    uint32_t i = 0, j = 0;
    while (i < ma || j < mb) {
      bool step_a;
      if (i == ma)
        step_a = false;
      else if (j == mb)
        step_a = true;
      else {
        const float da = need_weights ? std::abs(wa[i + 1] - wb[j]) : 1.0f;
        const float db = need_weights ? std::abs(wa[i] - wb[j + 1]) : 1.0f;
        if (da != db)
          step_a = da < db;
        else  // a tie (always for one edge each): take the shorter diagonal
          step_a =
              dist2(a[from.a + i + 1], b[from.b + j]) <= dist2(a[from.a + i], b[from.b + j + 1]);
      }
      const uint32_t ia = base_a + from.a + i, jb = base_b + from.b + j;
      if (step_a) {
        tri[0] = ia;
        tri[1] = jb;
        tri[2] = ia + 1;
        ++i;
      } else {
        tri[0] = ia;
        tri[1] = jb;
        tri[2] = jb + 1;
        ++j;
      }
      tri += 3;
      *edge++ = {from.a + i, from.b + j};
    }
  }

  void tile(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t base_a, uint32_t base_b,
            const TilingOptions& options, uint32_t* tri, CrossEdge* edge) {
    const TilingWeights mode = options.weights;
    const uint32_t na = uint32_t(a.size()), nb = uint32_t(b.size());
    // F = 1 partition: sweep the clean vertices of both outlines in x; a cut pairs the last
    // clean vertex seen on each side, valid where neither outline is multi-valued.
    const uint32_t ca = clean_vertices(a, s.clean_a), cb = clean_vertices(b, s.clean_b);
    CrossEdge* cuts = s.cuts.data();
    uint32_t ncut = 0;
    cuts[ncut++] = {0, 0};
    uint32_t pa = 0, pb = 0;
    int64_t last_a = -1, last_b = -1;
    while (options.partition && (pa < ca || pb < cb)) {
      const bool take_a = pb == cb || (pa < ca && a[s.clean_a[pa]].x <= b[s.clean_b[pb]].x);
      const float x = take_a ? a[s.clean_a[pa]].x : b[s.clean_b[pb]].x;
      if (take_a)
        last_a = s.clean_a[pa++];
      else
        last_b = s.clean_b[pb++];
      if (last_a < 0 || last_b < 0) continue;
      // Single-valued at x: x is the vertex itself, or the next vertex is also clean (a
      // clean edge follows), or the outline has ended.
      const auto single = [x](std::span<const Vec2f> p, int64_t last, uint32_t next_pos,
                              uint32_t count, const std::vector<uint32_t>& clean) {
        return p[size_t(last)].x == x || size_t(last) + 1 == p.size() ||
               (next_pos < count && clean[next_pos] == uint32_t(last) + 1);
      };
      if (!single(a, last_a, pa, ca, s.clean_a) || !single(b, last_b, pb, cb, s.clean_b)) continue;
      const CrossEdge c{uint32_t(last_a), uint32_t(last_b)};
      if (c.a != cuts[ncut - 1].a || c.b != cuts[ncut - 1].b) cuts[ncut++] = c;
    }
    if (cuts[ncut - 1].a != na - 1 || cuts[ncut - 1].b != nb - 1) cuts[ncut++] = {na - 1, nb - 1};

    *edge++ = {0, 0};
    for (uint32_t c = 0; c + 1 < ncut; ++c)
      tile_segment(a, b, cuts[c], cuts[c + 1], base_a, base_b, mode, tri, edge);
  }
};

void tile_strip(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t base_a,
                uint32_t base_b, const TilingOptions& options, TilingScratch& scratch,
                uint32_t* triangles, CrossEdge* edges) {
  if (a.empty() || b.empty()) return;
  scratch.reserve(std::max(a.size(), b.size()));
  TilingWork{scratch}.tile(a, b, base_a, base_b, options, triangles, edges);
}

void chain_weights(std::span<const Vec2f> p, TilingWeights weights, TilingScratch& scratch,
                   std::span<float> w) {
  if (p.empty() || w.size() < p.size()) return;
  scratch.reserve(p.size());
  TilingWork{scratch}.weights(p, weights, w.data());
}

}  // namespace breakwave
