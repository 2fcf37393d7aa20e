// Smooth vertex normals and the final vertex write. The normal at a vertex is the cross
// product of the tangent across the lines (from the mean tiling neighbour on the previous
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
      float cx, cy, cz;                                    // across the lines
      if (w.prev_n[i] == 0 && w.next_n[i] == 0) {
        cx = 0, cy = 0, cz = 1;
      } else {
        const float inv_p = w.prev_n[i] ? 1.0f / float(w.prev_n[i]) : 0.0f;
        const float inv_n = w.next_n[i] ? 1.0f / float(w.next_n[i]) : 0.0f;
        const float pxm = w.prev_n[i] ? w.prev_x[i] * inv_p : x[i], pym = w.prev_n[i] ? w.prev_y[i] * inv_p : y[i];
        const float nxm = w.next_n[i] ? w.next_x[i] * inv_n : x[i], nym = w.next_n[i] ? w.next_y[i] * inv_n : y[i];
        cx = nxm - pxm, cy = nym - pym;
        cz = (w.next_n[i] ? z_next : z) - (w.prev_n[i] ? z_prev : z);
      }
      // n = across x along (counter-clockwise seen from outside: up for a flat sea).
      float nx = cy * 0.0f - cz * ay, ny = cz * ax - cx * 0.0f, nz = cx * ay - cy * ax;
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (len > 1e-20f && std::isfinite(len)) {
        nx /= len, ny /= len, nz /= len;
      } else {
        nx = 0, ny = 1, nz = 0;
      }
      v[i] = {x[i], y[i], z, nx, ny, nz, 0.0f};
    }
  }
}

}  // namespace breakwave
