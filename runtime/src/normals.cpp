// Smooth vertex normals and the final vertex write. The normal at a vertex is the cross
// product of the tangent across the lines (from the nearest tiling neighbour on the previous
// line to the one on the next) and the tangent along its outline (central differences):
// the grid-like structure of the surface gives smooth normals without a pass over triangles.
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::stage_normals(uint32_t begin, uint32_t end, BuildWorker::Impl& w, FrameGeometry& out) {
  const float* sx = final_x();
  const float* sy = final_y();
  for (uint32_t b = begin; b < end; ++b) {
    gather_neighbours(b, sx, sy, w);
    const uint32_t base = vbase[b], n = vbase[b + 1] - base;
    const float z = line_z(b);
    const float z_prev = b > 0 ? line_z(b - 1) : z, z_next = b + 1 < built_count ? line_z(b + 1) : z;
    const float* x = sx + base;
    const float* y = sy + base;
    SurfaceVertex* v = out.vertices.data() + base;
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
      const float ax = x[i1] - x[i0], ay = y[i1] - y[i0];  // along the outline
      // Across: (mean on the next line) - (mean on the previous line), each side falling back to
      // the vertex itself, scaled by both counts so no division is needed (only the direction counts).
      const BuildWorker::Impl::Neighbours& g = w.nb[i];
      const float cp = g.prev_n ? float(g.prev_n) : 1.0f, cn = g.next_n ? float(g.next_n) : 1.0f;
      const float spx = g.prev_n ? g.prev_x : x[i], spy = g.prev_n ? g.prev_y : y[i];
      const float snx = g.next_n ? g.next_x : x[i], sny = g.next_n ? g.next_y : y[i];
      float cx = snx * cp - spx * cn, cy = sny * cp - spy * cn;
      float cz = ((g.next_n ? z_next : z) - (g.prev_n ? z_prev : z)) * cp * cn;
      if (g.prev_n == 0 && g.next_n == 0) cx = 0, cy = 0, cz = 1;
      // n = across x along (counter-clockwise seen from outside: up for a flat sea).
      float nx = -cz * ay, ny = cz * ax, nz = cx * ay - cy * ax;
      const float len2 = nx * nx + ny * ny + nz * nz;
      if (len2 > 1e-30f && len2 < 1e30f) {
        const float inv = 1.0f / std::sqrt(len2);
        nx *= inv, ny *= inv, nz *= inv;
      } else {
        nx = 0, ny = 1, nz = 0;
      }
      v[i] = {x[i], y[i], z, nx, ny, nz, 0.0f};
    }
  }
}

}  // namespace breakwave
