// Smooth vertex normals and the final vertex write. The normal at a vertex is the cross
// product of the tangent across the lines (from the nearest tiling neighbour on the previous
// line to the one on the next) and the tangent along its outline (central differences):
// the grid-like structure of the surface gives smooth normals without a pass over triangles.
// Per line: the gathers, then the arithmetic (branch-free, so it vectorises), then the write.
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

// The normal (mx, my, mz) made unit, or straight up where it has no length (or overflows).
struct Normal {
  float x, y, z;
};
inline Normal unit_normal(float mx, float my, float mz) {
  const float len2 = mx * mx + my * my + mz * mz;
  const bool ok = (len2 > 1e-30f) & (len2 < 1e30f);  // & not &&: no branch
  const float inv = 1.0f / std::sqrt(ok ? len2 : 1.0f);
  return {ok ? mx * inv : 0.0f, ok ? my * inv : 1.0f, ok ? mz * inv : 0.0f};
}

// The normals of vertices 1 .. n-2 (the same arithmetic as the ends'), written out as a plain
// loop over restrict pointers so that it vectorises: unit (kUnit) or as they come, for
// place_line to make unit once it has bent them.
template <bool kUnit>
void interior_normals(const float* __restrict x, const float* __restrict y,
                      const float* __restrict cx, const float* __restrict cy, float cz, uint32_t n,
                      float* __restrict nx, float* __restrict ny, float* __restrict nz) {
  for (uint32_t i = 1; i + 1 < n; ++i) {
    const float ax = x[i + 1] - x[i - 1], ay = y[i + 1] - y[i - 1];
    const float mx = -cz * ay, my = cz * ax, mz = cx[i] * ay - cy[i] * ax;
    const Normal u = kUnit ? unit_normal(mx, my, mz) : Normal{mx, my, mz};
    nx[i] = u.x, ny[i] = u.y, nz[i] = u.z;
  }
}

// One line into the world (a plain loop over restrict pointers too): flume x along the line's
// direction N, z along T = (-N.z, N.x); the normal (as it comes) goes through the inverse
// transpose of the bend, whose z scale is 1 - bend x, and is made unit. Writes world x and z
// to wx, wz.
void place_line(const LineFrame& l, const float* __restrict x, uint32_t n, float* __restrict nx,
                float* __restrict ny, float* __restrict nz, float* __restrict wx,
                float* __restrict wz) {
  for (uint32_t i = 0; i < n; ++i) {
    const float c = nz[i] / (1.0f - l.bend * x[i]);
    const Normal u = unit_normal(nx[i] * l.nx - c * l.nz, ny[i], nx[i] * l.nz + c * l.nx);
    nx[i] = u.x, ny[i] = u.y, nz[i] = u.z;
    wx[i] = l.ox + x[i] * l.nx, wz[i] = l.oz + x[i] * l.nz;
  }
}

}  // namespace

void WaveInstance::Impl::stage_normals(uint32_t begin, uint32_t end, BuildWorker::Impl& w) {
  const uint32_t lvl = stages.passes;
  float* __restrict cx = w.line_scratch.data();
  float* __restrict cy = cx + max_vertices;
  float* __restrict nx = cy + max_vertices;
  float* __restrict ny = nx + max_vertices;
  float* __restrict nz = ny + max_vertices;
  for (uint32_t b = begin; b < end; ++b) {
    const uint32_t n = vbase[b + 1] - vbase[b];
    if (n == 0) continue;
    const LineXY self = level(lvl, b);
    const float z = line_z(b);
    // Across: (neighbour on the next line) - (neighbour on the previous line), a missing side
    // falling back to the vertex itself (chosen per line; a line alone has across = +z).
    LineXY lp = self, ln = self;
    const uint32_t *ip = identity.data(), *in = identity.data();
    float z_prev = z, z_next = z;
    if (prev_link[b]) lp = level(lvl, b - 1), ip = prev_link[b], z_prev = line_z(b - 1);
    if (next_link[b]) ln = level(lvl, b + 1), in = next_link[b], z_next = line_z(b + 1);
    const float cz = prev_link[b] || next_link[b] ? z_next - z_prev : 1.0f;
    for (uint32_t i = 0; i < n; ++i) {
      cx[i] = ln.x[in[i]] - lp.x[ip[i]];
      cy[i] = ln.y[in[i]] - lp.y[ip[i]];
    }
    const float* __restrict x = self.x;
    const float* __restrict y = self.y;
    const auto normal = [&](uint32_t i, uint32_t i0, uint32_t i1) {
      const float ax = x[i1] - x[i0], ay = y[i1] - y[i0];  // along the outline
      // n = across x along (counter-clockwise seen from outside: up for a flat sea).
      const float mx = -cz * ay, my = cz * ax, mz = cx[i] * ay - cy[i] * ax;
      const Normal u = placed ? Normal{mx, my, mz} : unit_normal(mx, my, mz);  // placed: later
      nx[i] = u.x, ny[i] = u.y, nz[i] = u.z;
    };
    normal(0, 0, n > 1 ? 1 : 0);  // one-sided tangents at the ends, central differences inside
    if (n > 1) normal(n - 1, n - 2, n - 1);
    if (!placed) {
      interior_normals<true>(x, y, cx, cy, cz, n, nx, ny, nz);
    } else {
      interior_normals<false>(x, y, cx, cy, cz, n, nx, ny, nz);
    }
    const float* foam_of = foam.data() + line_offset(b);
    SurfaceVertex* v = out_vertices + vbase[b];
    if (!placed) {
      for (uint32_t i = 0; i < n; ++i) v[i] = {x[i], y[i], z, nx[i], ny[i], nz[i], foam_of[i]};
    } else {
      place_line(line_world[built[b]], x, n, nx, ny, nz, cx, cy);  // the across terms are spent
      for (uint32_t i = 0; i < n; ++i)
        v[i] = {cx[i], y[i] + world_y, cy[i], nx[i], ny[i], nz[i], foam_of[i]};
    }
    if (!out_velocities) continue;
    // The kinematic condition: the water's velocity normal to a surface y = h is h_t n_y n.
    std::array<float, 3>* vel = out_velocities + vbase[b];
    const uint32_t f = sampler.frame(built[b]);
    const float wz = taper_z(built[b]), x0 = frame_box[f].x0;
    for (uint32_t i = 0; i < n; ++i) {
      const float s = height_rate(f, x[i]) * v[i].ny * wz * taper_x(x[i], x0);
      vel[i] = {s * v[i].nx, s * v[i].ny, s * v[i].nz};
    }
  }
}

}  // namespace breakwave
