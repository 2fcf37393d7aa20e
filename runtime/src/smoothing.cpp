// The second smoothing pass (paper sec. 3.3): each vertex moves towards the mean of its
// nearest tiling neighbours on the two adjacent lines, so the small phase
// differences between lines do not show as ridges along z. Only the part of that move
// across its own outline is kept (the part along the outline would slide vertices along
// it, which distorts the outline where vertices are sparse, e.g. after decimation, and
// at its ends); z stays the line's.
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::gather_neighbours(uint32_t b, const float* sx, const float* sy,
                                           BuildWorker::Impl& w) const {
  // A vertex's neighbour on an adjacent line is the nearest of the vertices the tiling joins it
  // to there (not their mean: a fan of many vertices along a curve has its mean inside the
  // curve, which would pull sparse, e.g. decimated, outlines off their shape). The tiling edges
  // of a strip form a monotone staircase (both ends non-decreasing) that visits every vertex of
  // both outlines, so the edges of one vertex are one consecutive run.
  const uint32_t n = vbase[b + 1] - vbase[b];
  const float* own_x = sx + vbase[b];
  const float* own_y = sy + vbase[b];
  BuildWorker::Impl::Neighbours* nb = w.nb.data();
  const auto nearest_runs = [&](const CrossEdge* e, const CrossEdge* end, bool own_is_b, uint32_t other,
                                float BuildWorker::Impl::Neighbours::*out_x, float BuildWorker::Impl::Neighbours::*out_y,
                                uint32_t BuildWorker::Impl::Neighbours::*out_n) {
    while (e < end) {
      const uint32_t v = own_is_b ? e->b : e->a;
      const float vx = own_x[v], vy = own_y[v];
      float best = INFINITY, bx = vx, by = vy;
      for (; e < end && (own_is_b ? e->b : e->a) == v; ++e) {
        const uint32_t o = other + (own_is_b ? e->a : e->b);
        const float dx = sx[o] - vx, dy = sy[o] - vy, d = dx * dx + dy * dy;
        if (d < best) best = d, bx = sx[o], by = sy[o];
      }
      nb[v].*out_x = bx, nb[v].*out_y = by, nb[v].*out_n = 1;
    }
  };
  using N = BuildWorker::Impl::Neighbours;
  if (b > 0 && strip_after[b - 1] >= 0 && n > 0) {  // strip (b-1, b): this line is its second outline
    const uint32_t s = uint32_t(strip_after[b - 1]);
    nearest_runs(edges.data() + edge_base[s], edges.data() + edge_base[s + 1], true, vbase[b - 1], &N::prev_x,
                 &N::prev_y, &N::prev_n);
  } else {
    for (uint32_t i = 0; i < n; ++i) nb[i].prev_x = nb[i].prev_y = 0, nb[i].prev_n = 0;
  }
  if (strip_after[b] >= 0 && n > 0) {  // strip (b, b+1): this line is its first outline
    const uint32_t s = uint32_t(strip_after[b]);
    nearest_runs(edges.data() + edge_base[s], edges.data() + edge_base[s + 1], false, vbase[b + 1], &N::next_x,
                 &N::next_y, &N::next_n);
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
