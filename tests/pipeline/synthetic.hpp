// Synthetic particle sets for the pipeline tests: lattices of fluid filling a shape, wall rows.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

#include "breakwave/bake/particle_frame.hpp"

namespace breakwave::bake::testing {

inline void add_particle(ParticleFrame& f, ParticleType type, double x, double y, float vx = 0,
                         float vy = 0, float density_ratio = 1) {
  f.id.push_back(static_cast<uint32_t>(f.id.size()));
  f.type.push_back(type);
  f.x.push_back(static_cast<float>(x));
  f.y.push_back(static_cast<float>(y));
  f.vx.push_back(vx);
  f.vy.push_back(vy);
  f.density_ratio.push_back(density_ratio);
}

// Fluid on the lattice (x0 + i l0, y0 + j l0) wherever inside(x, y) holds, in [x0,x1]x[y0,y1].
inline void fill_fluid(ParticleFrame& f, double x0, double x1, double y0, double y1,
                       const std::function<bool(double, double)>& inside) {
  const double l0 = f.l0;
  for (int j = 0; y0 + j * l0 <= y1 + 1e-9; ++j)
    for (int i = 0; x0 + i * l0 <= x1 + 1e-9; ++i) {
      const double x = x0 + i * l0, y = y0 + j * l0;
      if (inside(x, y)) add_particle(f, ParticleType::fluid, x, y);
    }
}

// A straight row of wall particles from (xa, ya) to (xb, yb) at spacing l0.
inline void wall_line(ParticleFrame& f, double xa, double ya, double xb, double yb) {
  const double len = std::hypot(xb - xa, yb - ya);
  const int n = static_cast<int>(std::round(len / f.l0));
  for (int k = 0; k <= n; ++k) {
    const double t = n ? static_cast<double>(k) / n : 0;
    add_particle(f, ParticleType::wall, xa + t * (xb - xa), ya + t * (yb - ya));
  }
}

// A flume: paddle column at x = -l0, bed at y = -l0 (two layers) from the paddle to x_end.
inline void flume_walls(ParticleFrame& f, double x_end, double paddle_top) {
  const double l0 = f.l0;
  wall_line(f, -l0, -l0, -l0, paddle_top);
  wall_line(f, -2 * l0, -2 * l0, -2 * l0, paddle_top);
  wall_line(f, 0, -l0, x_end, -l0);
  wall_line(f, 0, -2 * l0, x_end, -2 * l0);
}

// Moves every fluid particle by a Gaussian offset of sigma * l0 (the disorder of MPS).
inline void jitter_fluid(ParticleFrame& f, double sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, static_cast<float>(sigma * f.l0));
  for (size_t k = 0; k < f.size(); ++k)
    if (f.type[k] == ParticleType::fluid) {
      f.x[k] += n(rng);
      f.y[k] += n(rng);
    }
}

}  // namespace breakwave::bake::testing
