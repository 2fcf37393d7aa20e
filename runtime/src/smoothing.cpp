// The second smoothing pass (paper sec. 3.3): each vertex moves towards the mean of its
// nearest tiling neighbours on the two adjacent lines, so the small phase
// differences between lines do not show as ridges along z. Only the part of that move
// across its own outline is kept (the part along the outline would slide vertices along
// it, which distorts the outline where vertices are sparse, e.g. after decimation, and
// at its ends); z stays the line's.
#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::gather_neighbours(uint32_t b, const float* sx, const float* sy,
                                           BuildWorker::Impl& w) const {
  // A vertex's neighbour on an adjacent line is the nearest of the vertices the tiling joins it
  // to there (linked once per build by link_nearest), not their mean: a fan of many vertices
  // along a curve has its mean inside the curve, which would pull sparse, e.g. decimated,
  // outlines off their shape.
  const uint32_t base = vbase[b], n = vbase[b + 1] - base;
  BuildWorker::Impl::Neighbours* nb = w.nb.data();
  const uint32_t* prev = prev_of.data() + base;
  const uint32_t* next = next_of.data() + base;
  for (uint32_t i = 0; i < n; ++i) {
    BuildWorker::Impl::Neighbours& g = nb[i];
    if (prev[i] != kNoVertex) g.prev_x = sx[prev[i]], g.prev_y = sy[prev[i]], g.prev_n = 1;
    else g.prev_x = g.prev_y = 0, g.prev_n = 0;
    if (next[i] != kNoVertex) g.next_x = sx[next[i]], g.next_y = sy[next[i]], g.next_n = 1;
    else g.next_x = g.next_y = 0, g.next_n = 0;
  }
}

void WaveInstance::Impl::stage_smoothing(uint32_t pass, uint32_t begin, uint32_t end, BuildWorker::Impl& w) {
  const bool from_p = pass % 2 == 0;
  const float* sx = from_p ? px.data() : qx.data();
  const float* sy = from_p ? py.data() : qy.data();
  float* dx = from_p ? qx.data() : px.data();
  float* dy = from_p ? qy.data() : py.data();
  const float weight = settings.smoothing.weight;
  for (uint32_t b = begin; b < end; ++b) {
    gather_neighbours(b, sx, sy, w);
    const uint32_t base = vbase[b], n = vbase[b + 1] - base;
    const float* x = sx + base;
    const float* y = sy + base;
    for (uint32_t i = 0; i < n; ++i) {
      const BuildWorker::Impl::Neighbours& g = w.nb[i];
      const uint32_t count = g.prev_n + g.next_n;
      const uint32_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
      const float tx = x[i1] - x[i0], ty = y[i1] - y[i0], t2 = tx * tx + ty * ty;
      if (count == 0 || !(t2 > 0)) {
        dx[base + i] = x[i];
        dy[base + i] = y[i];
        continue;
      }
      const float inv = 1.0f / float(count);
      float mx = (g.prev_x + g.next_x) * inv - x[i], my = (g.prev_y + g.next_y) * inv - y[i];
      const float along = (mx * tx + my * ty) / t2;  // remove the component along the outline
      mx -= along * tx, my -= along * ty;
      dx[base + i] = x[i] + weight * mx;
      dy[base + i] = y[i] + weight * my;
    }
  }
}

}  // namespace breakwave
