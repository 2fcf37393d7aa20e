// Per-vertex foam of a stored frame (see FoamSettings): whitecaps on the overturning lip and
// where splash candidates are, found once at create so a build only copies the factor.
#include <algorithm>
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

// The exact splash sum visits, for each vertex, the candidates within splash_radius of it in
// x. When that count is above this (a hostile or absurdly dense file: every vertex next to
// every candidate), the candidates are first merged per cell of splash_radius / kCellsPerRadius,
// which bounds the visits per vertex by (2 kCellsPerRadius + 1)^2.
constexpr uint64_t kExactVisitsFixed = uint64_t(1) << 20;
constexpr uint64_t kExactVisitsPerItem = 64;
constexpr int kCellsPerRadius = 8;

float kernel(float d2, float R2) { return d2 < R2 ? (1 - d2 / R2) * (1 - d2 / R2) : 0.0f; }

// Splash candidates merged per grid cell: weight (how many) and their centroid, sorted by
// cell (column, then row) so each vertex finds its cells by binary search.
struct Cell {
  int64_t cx, cy;
  double x, y, weight;
};

uint64_t splash_by_cells(std::span<const Vec2f> p, std::span<const SplashParticle> splash,
                         const FoamSettings& s, std::span<float> foam) {
  const float R = s.splash_radius, R2 = R * R;
  const double h = double(R) / kCellsPerRadius;
  double x0 = INFINITY, y0 = INFINITY;
  for (const SplashParticle& q : splash)
    x0 = std::min(x0, double(q.x)), y0 = std::min(y0, double(q.y));
  // Cell indices of a point; clamped so an absurdly small radius cannot overflow them.
  const auto cell = [&](double v, double origin) {
    return int64_t(std::clamp(std::floor((v - origin) / h), -4e18, 4e18));
  };
  std::vector<Cell> cells(splash.size());
  for (size_t k = 0; k < splash.size(); ++k)
    cells[k] = {cell(splash[k].x, x0), cell(splash[k].y, y0), splash[k].x, splash[k].y, 1.0f};
  const auto before = [](const Cell& a, const Cell& b) {
    return a.cx < b.cx || (a.cx == b.cx && a.cy < b.cy);
  };
  std::sort(cells.begin(), cells.end(), before);
  size_t merged = 0;  // sum x, y per cell, then divide: the centroid
  for (size_t k = 0; k < cells.size(); ++k) {
    if (merged > 0 && cells[merged - 1].cx == cells[k].cx && cells[merged - 1].cy == cells[k].cy) {
      Cell& c = cells[merged - 1];
      c.x += cells[k].x, c.y += cells[k].y, c.weight += 1;
    } else {
      cells[merged++] = cells[k];
    }
  }
  cells.resize(merged);
  for (Cell& c : cells) c.x /= c.weight, c.y /= c.weight;
  uint64_t visits = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const int64_t cx = cell(p[i].x, x0), cy0 = cell(p[i].y - R, y0), cy1 = cell(p[i].y + R, y0);
    float sum = 0;
    for (int64_t c = cx - kCellsPerRadius - 1; c <= cx + kCellsPerRadius + 1; ++c) {
      auto it = std::lower_bound(cells.begin(), cells.end(), Cell{c, cy0, 0, 0, 0}, before);
      for (; it != cells.end() && it->cx == c && it->cy <= cy1; ++it, ++visits) {
        const float dx = float(it->x - p[i].x), dy = float(it->y - p[i].y);
        sum += float(it->weight) * kernel(dx * dx + dy * dy, R2);
      }
    }
    foam[i] = std::max(foam[i], std::min(1.0f, sum / s.splash_full));
  }
  return visits + splash.size();
}

}  // namespace

uint64_t outline_foam(std::span<const Vec2f> p, std::span<const SplashParticle> splash,
                      const FoamSettings& s, std::vector<uint32_t>& order, std::span<float> foam) {
  const size_t n = p.size();
  if (n == 0) return 0;
  // Lip: where the outline runs backwards (against the wave travel, +x), it has overturned:
  // 1 once the tangent points at least 30 degrees back past the vertical (-t_x / |t| >= 0.5).
  for (size_t i = 0; i < n; ++i) {
    const size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
    const float tx = p[i1].x - p[i0].x, ty = p[i1].y - p[i0].y, len = std::sqrt(tx * tx + ty * ty);
    foam[i] = len > 0 ? std::clamp(-2.0f * tx / len, 0.0f, 1.0f) : 0.0f;
  }
  // Spread it along the outline, falling off linearly with arc length, both ways: the tip and
  // the top of the curl foam too, not only its underside.
  const auto edge = [&](size_t i) {
    return std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y) / s.lip_spread;
  };
  for (size_t i = 1; i < n; ++i) foam[i] = std::max(foam[i], foam[i - 1] - edge(i - 1));
  for (size_t i = n - 1; i-- > 0;) foam[i] = std::max(foam[i], foam[i + 1] - edge(i));

  // Splash: candidates within splash_radius, each weighted by the kernel (1 - d^2/R^2)^2;
  // splash_full of them at the vertex make full foam. Candidates sorted by x bound the search.
  if (splash.empty()) return n;
  order.resize(splash.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return splash[a].x < splash[b].x || (splash[a].x == splash[b].x && a < b);
  });
  const float R = s.splash_radius, R2 = R * R;
  const auto window = [&](float x) {
    return std::lower_bound(order.begin(), order.end(), x - R,
                            [&](uint32_t a, float v) { return splash[a].x < v; });
  };
  // What the exact sum would visit, counted first (two binary searches a vertex).
  uint64_t visits = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto last = std::upper_bound(order.begin(), order.end(), p[i].x + R,
                                       [&](float v, uint32_t a) { return v < splash[a].x; });
    visits += uint64_t(std::max<ptrdiff_t>(0, last - window(p[i].x)));
  }
  if (visits > kExactVisitsFixed + kExactVisitsPerItem * (n + splash.size()))
    return n + splash_by_cells(p, splash, s, foam);
  for (size_t i = 0; i < n; ++i) {
    float sum = 0;
    for (auto it = window(p[i].x); it != order.end() && splash[*it].x <= p[i].x + R; ++it) {
      const float dx = splash[*it].x - p[i].x, dy = splash[*it].y - p[i].y, d2 = dx * dx + dy * dy;
      if (d2 < R2) sum += (1 - d2 / R2) * (1 - d2 / R2);
    }
    foam[i] = std::max(foam[i], std::min(1.0f, sum / s.splash_full));
  }
  return n + splash.size() + visits;
}

}  // namespace breakwave
