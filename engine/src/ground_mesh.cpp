// The ground or wharf mesh, and the world around the wave.
#include "ground_mesh.hpp"

#include <array>
#include <cmath>

namespace breakwave::engine::detail {

void build_ground_mesh(std::span<const Vec2f> profile, float scale, std::span<const float> z_breaks,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices,
                       std::span<const Vec2f> normals) {
  for (size_t k = 1; k < z_breaks.size(); ++k) {
    const float z0 = z_breaks[k - 1], z1 = z_breaks[k];
    for (size_t i = 1; i < profile.size(); ++i) {
      const float x0 = profile[i - 1].x * scale, y0 = profile[i - 1].y * scale;
      const float x1 = profile[i].x * scale, y1 = profile[i].y * scale;
      const float dx = x1 - x0, dy = y1 - y0;
      const float length = std::sqrt(dx * dx + dy * dy);
      if (!(length > 0.0f)) continue;
      const Vec2f own{-dy / length, dx / length};
      const auto at = [&](size_t p) {
        return p < normals.size() && !(normals[p] == Vec2f{}) ? normals[p] : own;
      };
      const Vec2f n0 = at(i - 1), n1 = at(i);
      const auto base = static_cast<uint32_t>(vertices.size());
      vertices.push_back({x0, y0, z0, n0.x, n0.y, 0.0f});
      vertices.push_back({x1, y1, z0, n1.x, n1.y, 0.0f});
      vertices.push_back({x1, y1, z1, n1.x, n1.y, 0.0f});
      vertices.push_back({x0, y0, z1, n0.x, n0.y, 0.0f});
      for (uint32_t c : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + c);
    }
  }
}

void build_ground_mesh(std::span<const Vec2f> profile, float scale, float z_min, float z_max,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices) {
  vertices.clear();
  indices.clear();
  const float z[] = {z_min, z_max};
  build_ground_mesh(profile, scale, z, vertices, indices);
}

std::vector<Vec2f> smooth_normals(std::span<const Vec2f> profile, float dry_y) {
  std::vector<Vec2f> out(profile.size());
  const float kMinCosTurn = 0.866f;  // cos 30 degrees
  for (size_t i = 1; i + 1 < profile.size(); ++i) {
    const Vec2f a = profile[i - 1], p = profile[i], b = profile[i + 1];
    const float ax = p.x - a.x, ay = p.y - a.y, bx = b.x - p.x, by = b.y - p.y;
    const float la = std::sqrt(ax * ax + ay * ay), lb = std::sqrt(bx * bx + by * by);
    if (!(p.y > dry_y) || !(la > 0.0f) || !(lb > 0.0f)) continue;
    if ((ax * bx + ay * by) < kMinCosTurn * la * lb) continue;  // a corner: keep it sharp
    const float cx = ax + bx, cy = ay + by;                     // the chord a -> b
    const float lc = std::sqrt(cx * cx + cy * cy);
    out[i] = {-cy / lc, cx / lc};
  }
  return out;
}

std::vector<float> widening_breaks(float lo, float hi, float step, float reach, int inner) {
  std::vector<float> outside;  // distances beyond an end: step, 3 step, 7 step, ... reach
  for (float d = step; d < reach; d = 2.0f * d + step) outside.push_back(d);
  outside.push_back(reach);
  std::vector<float> breaks;
  for (size_t i = outside.size(); i-- > 0;) breaks.push_back(lo - outside[i]);
  for (int i = 0; i < inner; ++i)
    breaks.push_back(lo + (hi - lo) * static_cast<float>(i) / static_cast<float>(inner));
  breaks.push_back(hi);
  for (float d : outside) breaks.push_back(hi + d);
  return breaks;
}

std::vector<Vec2f> shore_profile(std::span<const Vec2f> world_profile, float keep_x,
                                 float wave_height) {
  std::vector<Vec2f> out;
  size_t i = 0;
  for (; i < world_profile.size() && world_profile[i].x < keep_x; ++i)
    out.push_back(world_profile[i]);
  if (i == 0 || i == world_profile.size() || !(wave_height > 0.0f))
    return {world_profile.begin(), world_profile.end()};
  const Vec2f a = world_profile[i - 1], b = world_profile[i];
  const float t = b.x > a.x ? (keep_x - a.x) / (b.x - a.x) : 1.0f;
  Vec2f p{keep_x, a.y + (b.y - a.y) * t};
  out.push_back(p);
  const float h = wave_height;
  const auto go = [&](float dx, float dy) {
    p = {p.x + dx * h, p.y + dy * h};
    out.push_back(p);
  };
  go(8.0f, 0.8f);  // the beach face, 1:10
  go(6.0f, 0.3f);  // the backshore
  // Two dunes, rounded (a raised cosine in a few facets), no face steeper than about 1:2,
  // the second lower and wider.
  for (const auto [width, rise, fall] :
       {std::array<float, 3>{12.0f, 1.5f, 0.8f}, {14.0f, 1.1f, 0.6f}}) {
    constexpr int kFacets = 8;
    float y_prev = 0.0f;
    for (int k = 1; k <= kFacets; ++k) {
      const float u = static_cast<float>(k) / kFacets;  // 0 .. 1 across the dune
      // Up by `rise` over the first 40 %, down by `fall` over the rest, smoothly.
      const float y = u < 0.4f
                          ? rise * 0.5f * (1.0f - std::cos(3.14159265f * u / 0.4f))
                          : rise - fall * 0.5f * (1.0f - std::cos(3.14159265f * (u - 0.4f) / 0.6f));
      go(width / kFacets, y - y_prev);
      y_prev = y;
    }
  }
  return out;
}

std::vector<Vec2f> continued_profile(std::span<const Vec2f> world_profile, float step,
                                     float reach) {
  std::vector<Vec2f> out;
  if (world_profile.empty()) return out;
  const std::vector<float> xs =
      widening_breaks(world_profile.front().x, world_profile.back().x, step, reach, 1);
  const size_t per_side = (xs.size() - 2) / 2;
  for (size_t i = 0; i < per_side; ++i) out.push_back({xs[i], world_profile.front().y});
  out.insert(out.end(), world_profile.begin(), world_profile.end());
  for (size_t i = xs.size() - per_side; i < xs.size(); ++i)
    out.push_back({xs[i], world_profile.back().y});
  return out;
}

}  // namespace breakwave::engine::detail
