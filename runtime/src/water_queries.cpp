// Water queries (WaveInstance::water_height and friends): the surface build() outputs, from
// each stored frame's top-surface height on a fine x grid (made once at create from the same
// decimated, scaled outlines the build tiles). Between lines the height is interpolated
// linearly in z, as the strips are; the smoothing passes are applied to the heights of the
// neighbouring lines at the same x (the build moves a vertex towards its nearest tiling
// neighbours, across its outline: at the same x and vertically where the surface is gentle),
// then the edge taper. The difference to the built mesh is measured in placement_test.cpp.
#include <algorithm>
#include <cmath>
#include <string>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

constexpr uint32_t kGridPerVertex = 4;  // grid cells per outline vertex of the longest outline
constexpr size_t kMaxGridFloats = 16u << 20;  // 64 MB at most for the height grids
constexpr uint32_t kMaxWindow = 2 * 16 + 2;   // lines a query reads: k - passes .. k + 1 + passes

}  // namespace

void WaveInstance::Impl::init_queries() {
  const size_t F = frame_box.size();
  uint32_t n = uint32_t(std::clamp<size_t>(kGridPerVertex * max_vertices, 2, 65536));
  while (n > 2 && size_t(n) * F > kMaxGridFloats) n /= 2;
  grid_n = n;
  grid_x0 = loop_box.x0;
  grid_dx = std::max(loop_box.x1 - loop_box.x0, 1e-6f) / float(n - 1);
  grid_inv_dx = 1.0f / grid_dx;
  heights.assign(size_t(n) * F, -INFINITY);
  for (size_t f = 0; f < F; ++f) {
    float* h = heights.data() + f * n;
    const uint32_t begin = frame_offset[f], end = frame_offset[f + 1];
    if (begin == end) {
      std::fill(h, h + n, still_water);
      continue;
    }
    // The top of the water: the highest crossing of each grid x by the outline's segments.
    for (uint32_t i = begin; i + 1 < end; ++i) {
      const Vec2f a = points[i], b = points[i + 1];
      const float lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
      const int j0 = std::max(0, int(std::ceil((lo - grid_x0) * grid_inv_dx)));
      const int j1 = std::min(int(n) - 1, int(std::floor((hi - grid_x0) * grid_inv_dx)));
      for (int j = j0; j <= j1; ++j) {
        const float x = grid_x0 + float(j) * grid_dx;
        const float y = hi > lo ? a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x) : std::max(a.y, b.y);
        h[j] = std::max(h[j], y);
      }
    }
    // Cells no segment crosses (beyond the ends, or between two grid x in one segment of a
    // single vertex): the nearest end's height, so interpolation near the ends stays sane.
    float last = points[begin].y;
    for (uint32_t j = 0; j < n; ++j) last = h[j] = std::isfinite(h[j]) ? h[j] : last;
  }
}

namespace {

// A query's place in the flume: line k + f (z = (k + f) z_step), flume x, and the world
// directions of flume x (N) there, with the bend's z scale 1 - bend x.
struct FlumePoint {
  bool inside = false;
  uint32_t k = 0;
  float f = 0, x = 0;
  float nx = 1, nz = 0, stretch = 1;
};

}  // namespace

WaterSample WaveInstance::Impl::evaluate(float X, float Z, int what) const {
  WaterSample out;
  out.height = world_y + still_water;
  const uint32_t n = settings.lines;
  FlumePoint p;
  if (!placed || straight) {
    float x = X, z = Z;
    if (placed) {
      const float dx = X - placement.position[0], dz = Z - placement.position[2];
      x = heading_cos * dx - heading_sin * dz, z = heading_sin * dx + heading_cos * dz;
      p.nx = heading_cos, p.nz = -heading_sin;
    }
    const float u = z / z_step;
    if (!(u >= 0 && u <= float(n - 1))) return out;
    p.k = std::min(uint32_t(u), n > 1 ? n - 2 : 0u);
    p.f = n > 1 ? u - float(p.k) : 0.0f;
    p.x = x;
  } else {
    // The line pair whose tangential offsets t_k = (P - O_k) . T_k change sign (t falls with k
    // wherever bend x < 1, which set_placement checked for the whole wave): a binary search
    // among the lines that cross the point's cell (all lines if they do not bracket it).
    const LineFrame* L = line_world.data();
    const auto t_of = [&](uint32_t k) {
      return (X - L[k].ox) * -L[k].nz + (Z - L[k].oz) * L[k].nx;
    };
    const auto x_of = [&](uint32_t k) { return (X - L[k].ox) * L[k].nx + (Z - L[k].oz) * L[k].nz; };
    if (n == 1) {
      if (std::abs(t_of(0)) > 0.5f * z_step) return out;
      p.x = x_of(0);
    } else {
      const float cx = (X - cell_x0) * cell_inv, cz = (Z - cell_z0) * cell_inv;
      if (!(cx >= 0 && cz >= 0 && cx < float(cells_x) && cz < float(cells_z))) return out;
      auto [lo, hi] = coast_cell[size_t(cz) * cells_x + size_t(cx)];
      float t_lo = t_of(lo), t_hi = t_of(hi);
      const bool in_cell = t_lo >= 0 && t_hi <= 0;
      if (!in_cell) lo = 0, hi = n - 1, t_lo = t_of(lo), t_hi = t_of(hi);
      if (!(t_lo >= 0 && t_hi <= 0) || lo == hi) return out;
      // The last k < hi with t_k >= 0. Among a cell's few lines t is close to linear in k, so
      // the secant between lo and hi lands on it or next to it and a step or two finds it;
      // over the whole wave a binary search (branch-free: the side is as good as random).
      // As t falls with k, both give the same line.
      uint32_t k = lo;
      if (!in_cell) {
        for (uint32_t len = hi - lo; len > 1;) {
          const uint32_t half = len / 2;
          k = t_of(k + half) >= 0 ? k + half : k;
          len -= half;
        }
      } else if (t_lo > t_hi) {
        k += std::min(hi - lo - 1, uint32_t(t_lo / (t_lo - t_hi) * float(hi - lo)));
      }
      float ta = t_of(k), tb = t_of(k + 1);
      while (ta < 0 && k > lo) tb = ta, ta = t_of(--k);
      while (tb >= 0 && k + 1 < hi) ta = tb, tb = t_of(++k + 1);
      p.k = k;
      p.f = ta - tb > 0 ? ta / (ta - tb) : 0.0f;
      p.x = x_of(k) + (x_of(k + 1) - x_of(k)) * p.f;
    }
    const LineFrame &a = L[p.k], &b = L[std::min(p.k + 1, n - 1)];
    p.nx = a.nx + (b.nx - a.nx) * p.f;
    p.nz = a.nz + (b.nz - a.nz) * p.f;
    p.stretch = 1.0f - (a.bend + (b.bend - a.bend) * p.f) * p.x;
  }
  const uint32_t k0 = p.k, k1 = std::min(p.k + 1, n - 1);
  const Box2 &b0 = frame_box[sampler.frame(k0)], &b1 = frame_box[sampler.frame(k1)];
  if (!(p.x >= std::max(b0.x0, b1.x0) && p.x <= std::min(b0.x1, b1.x1))) return out;

  // The grid cell (j, j + 1) and the smoothed, tapered heights of lines k0, k1 at both of its
  // ends, for this frame (h[0]) and, for the velocity, the next stored frame (h[1]).
  const float gx = std::clamp((p.x - grid_x0) * grid_inv_dx, 0.0f, float(grid_n - 1));
  const uint32_t j = std::min(uint32_t(gx), grid_n - 2);
  const float fx = gx - float(j);
  const uint32_t passes = settings.smoothing.passes, F = uint32_t(frame_box.size());
  const float w = settings.smoothing.weight;
  const int first = std::max(0, int(k0) - int(passes)),
            last = std::min(int(n) - 1, int(k0) + 1 + int(passes));
  float h[2][2][2];  // [frame now / next][line k0 / k1][cell end j / j + 1]
  for (int step = 0; step < (what >= 3 ? 2 : 1); ++step) {
    float buffer[2][kMaxWindow][2];
    float(*H)[2] = buffer[0];
    float(*G)[2] = buffer[1];
    for (int k = first; k <= last; ++k) {
      const uint32_t f = (sampler.frame(uint32_t(k)) + uint32_t(step)) % F;
      const float* row = heights.data() + size_t(f) * grid_n + j;
      H[k - first][0] = row[0], H[k - first][1] = row[1];
    }
    // Pass q: each line towards the mean of its neighbours (one that is missing: the other one
    // counted twice), as stage_smoothing does. Lines [lo, hi] hold valid values; a pass loses
    // one at each side that is not the wave's end.
    for (int q = 0, lo = first, hi = last; q < int(passes); ++q) {
      lo += lo > 0, hi -= hi < int(n) - 1;
      for (int k = lo; k <= hi; ++k) {
        const int l = k > 0 ? k - 1 : std::min(k + 1, int(n) - 1);
        const int r = k + 1 < int(n) ? k + 1 : std::max(k - 1, 0);
        for (int e = 0; e < 2; ++e) {
          const float self = H[k - first][e];
          G[k - first][e] = self + w * (0.5f * (H[l - first][e] + H[r - first][e]) - self);
        }
      }
      std::swap(H, G);
    }
    for (int line = 0; line < 2; ++line) {
      const uint32_t k = line ? k1 : k0;
      for (int e = 0; e < 2; ++e) h[step][line][e] = H[int(k) - first][e];
      if (!tapered()) continue;
      const float wz = taper_z(k), x0 = frame_box[sampler.frame(k)].x0;
      for (int e = 0; e < 2; ++e) {
        const float wx = taper_x(grid_x0 + float(j + uint32_t(e)) * grid_dx, x0);
        h[step][line][e] = still_water + (h[step][line][e] - still_water) * wz * wx;
      }
    }
  }
  const auto at = [&](int step, float fz) {
    const float a = h[step][0][0] + (h[step][0][1] - h[step][0][0]) * fx;
    const float c = h[step][1][0] + (h[step][1][1] - h[step][1][0]) * fx;
    return a + (c - a) * fz;
  };
  const float height = at(0, p.f);
  out.on_wave = true;
  out.height = height + world_y;
  if (what < 2) return out;
  // Slopes in the flume frame: along x within the cell, along z between the lines (whose
  // world spacing is z_step x stretch at this x).
  const float hx0 = h[0][0][1] - h[0][0][0], hx1 = h[0][1][1] - h[0][1][0];
  const float hx = (hx0 + (hx1 - hx0) * p.f) * grid_inv_dx;
  const float hz = n > 1 ? (at(0, 1.0f) - at(0, 0.0f)) / (z_step * p.stretch) : 0.0f;
  // Gradient in the world: hx along N, hz along T = (-N.z, N.x).
  const float gxw = hx * p.nx - hz * p.nz, gzw = hx * p.nz + hz * p.nx;
  const float g2 = gxw * gxw + gzw * gzw, inv = 1.0f / std::sqrt(1.0f + g2);
  out.normal = {-gxw * inv, inv, -gzw * inv};
  if (what < 3) return out;
  // Kinematic boundary condition: the water's velocity normal to the surface is the surface's
  // normal speed, h_t / sqrt(1 + |grad h|^2), along the normal.
  const float ht = (at(1, p.f) - height) / frame_seconds;
  const float vn = ht / (1.0f + g2);
  out.velocity = {-gxw * vn, vn, -gzw * vn};
  return out;
}

float WaveInstance::Impl::height_rate(uint32_t frame, float x) const {
  const float gx = std::clamp((x - grid_x0) * grid_inv_dx, 0.0f, float(grid_n - 1));
  const uint32_t j = std::min(uint32_t(gx), grid_n - 2),
                 next = (frame + 1) % uint32_t(frame_box.size());
  const float fx = gx - float(j);
  const float* a = heights.data() + size_t(frame) * grid_n + j;
  const float* b = heights.data() + size_t(next) * grid_n + j;
  return ((b[0] - a[0]) + ((b[1] - a[1]) - (b[0] - a[0])) * fx) / frame_seconds;
}

namespace {

Status bad_coordinate(const std::string& what) {
  return {StatusCode::invalid_argument, what + ": x or z is not finite"};
}

Status check_points(const char* what, std::span<const std::array<float, 2>> xz, size_t out_size,
                    const char* out_name) {
  if (out_size < xz.size())
    return {StatusCode::invalid_argument, std::string(what) + ": " + out_name + " holds " +
                                              std::to_string(out_size) + " values for " +
                                              std::to_string(xz.size()) + " points"};
  for (size_t i = 0; i < xz.size(); ++i)
    if (!std::isfinite(xz[i][0]) || !std::isfinite(xz[i][1]))
      return {StatusCode::invalid_argument,
              std::string(what) + ": xz[" + std::to_string(i) + "] is not finite"};
  return {};
}

}  // namespace

Result<float> WaveInstance::water_height(float x, float z, bool* on_wave) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return bad_coordinate("water_height");
  const WaterSample s = impl_->evaluate(x, z, 1);
  if (on_wave) *on_wave = s.on_wave;
  return s.height;
}

Result<std::array<float, 3>> WaveInstance::surface_normal(float x, float z, bool* on_wave) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return bad_coordinate("surface_normal");
  const WaterSample s = impl_->evaluate(x, z, 2);
  if (on_wave) *on_wave = s.on_wave;
  return s.normal;
}

Result<std::array<float, 3>> WaveInstance::water_velocity(float x, float z, bool* on_wave) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return bad_coordinate("water_velocity");
  const WaterSample s = impl_->evaluate(x, z, 3);
  if (on_wave) *on_wave = s.on_wave;
  return s.velocity;
}

Result<WaterSample> WaveInstance::sample_water(float x, float z) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return bad_coordinate("sample_water");
  return impl_->evaluate(x, z, 3);
}

Status WaveInstance::water_heights(std::span<const std::array<float, 2>> xz,
                                   std::span<float> heights, std::span<uint8_t> on_wave) const {
  if (Status s = check_points("water_heights", xz, heights.size(), "heights"); !s.ok()) return s;
  if (!on_wave.empty() && on_wave.size() < xz.size())
    return check_points("water_heights", xz, on_wave.size(), "on_wave");
  for (size_t i = 0; i < xz.size(); ++i) {
    const WaterSample s = impl_->evaluate(xz[i][0], xz[i][1], 1);
    heights[i] = s.height;
    if (!on_wave.empty()) on_wave[i] = s.on_wave;
  }
  return {};
}

Status WaveInstance::sample_water(std::span<const std::array<float, 2>> xz,
                                  std::span<WaterSample> out) const {
  if (Status s = check_points("sample_water", xz, out.size(), "out"); !s.ok()) return s;
  for (size_t i = 0; i < xz.size(); ++i) out[i] = impl_->evaluate(xz[i][0], xz[i][1], 3);
  return {};
}

}  // namespace breakwave
