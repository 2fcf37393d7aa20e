// The second smoothing pass (paper sec. 3.3): each vertex moves towards the mean of the
// vertices it is joined to on the adjacent lines by the tiling, so the small phase
// differences between lines do not show as ridges along z. Only the part of that move
// across its own outline is kept (the part along the outline would slide vertices along
// it, which distorts the outline where vertices are sparse, e.g. after decimation, and
// at its ends); z stays the line's.
#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::gather_neighbours(uint32_t b, const float* sx, const float* sy,
                                           BuildWorker::Impl& w) const {
  // The tiling edges of a strip form a monotone staircase (both ends non-decreasing) that
  // visits every vertex of both outlines, so the edges of one vertex are one consecutive run:
  // sum each run in registers and store it once (no read-modify-write chains through memory).
  const uint32_t n = vbase[b + 1] - vbase[b];
  BuildWorker::Impl::Neighbours* nb = w.nb.data();
  if (b > 0 && strip_after[b - 1] >= 0 && n > 0) {  // strip (b-1, b): this line is its second outline
    const uint32_t s = uint32_t(strip_after[b - 1]), other = vbase[b - 1];
    const CrossEdge* e = edges.data() + edge_base[s];
    const CrossEdge* end = edges.data() + edge_base[s + 1];
    while (e < end) {
      const uint32_t v = e->b;
      float x = 0, y = 0;
      uint32_t count = 0;
      for (; e < end && e->b == v; ++e, ++count) {
        x += sx[other + e->a];
        y += sy[other + e->a];
      }
      nb[v].prev_x = x, nb[v].prev_y = y, nb[v].prev_n = count;
    }
  } else {
    for (uint32_t i = 0; i < n; ++i) nb[i].prev_x = nb[i].prev_y = 0, nb[i].prev_n = 0;
  }
  if (strip_after[b] >= 0 && n > 0) {  // strip (b, b+1): this line is its first outline
    const uint32_t s = uint32_t(strip_after[b]), other = vbase[b + 1];
    const CrossEdge* e = edges.data() + edge_base[s];
    const CrossEdge* end = edges.data() + edge_base[s + 1];
    while (e < end) {
      const uint32_t v = e->a;
      float x = 0, y = 0;
      uint32_t count = 0;
      for (; e < end && e->a == v; ++e, ++count) {
        x += sx[other + e->b];
        y += sy[other + e->b];
      }
      nb[v].next_x = x, nb[v].next_y = y, nb[v].next_n = count;
    }
  } else {
    for (uint32_t i = 0; i < n; ++i) nb[i].next_x = nb[i].next_y = 0, nb[i].next_n = 0;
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
