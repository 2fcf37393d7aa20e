// The second smoothing pass (paper sec. 3.3): each vertex moves towards the mean of the
// vertices it is joined to on the adjacent lines by the tiling, so the small phase
// differences between lines do not show as ridges along z. x and y move; z stays the line's.
#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::gather_neighbours(uint32_t b, const float* sx, const float* sy,
                                           BuildWorker::Impl& w) const {
  const uint32_t n = vbase[b + 1] - vbase[b];
  for (uint32_t i = 0; i < n; ++i) {
    w.prev_x[i] = w.prev_y[i] = w.next_x[i] = w.next_y[i] = 0;
    w.prev_n[i] = w.next_n[i] = 0;
  }
  if (b > 0 && strip_after[b - 1] >= 0) {  // strip (b-1, b): this line is its second outline
    const uint32_t s = uint32_t(strip_after[b - 1]), other = vbase[b - 1];
    for (uint32_t e = edge_base[s]; e < edge_base[s + 1]; ++e) {
      const CrossEdge c = edges[e];
      w.prev_x[c.b] += sx[other + c.a];
      w.prev_y[c.b] += sy[other + c.a];
      ++w.prev_n[c.b];
    }
  }
  if (strip_after[b] >= 0) {  // strip (b, b+1): this line is its first outline
    const uint32_t s = uint32_t(strip_after[b]), other = vbase[b + 1];
    for (uint32_t e = edge_base[s]; e < edge_base[s + 1]; ++e) {
      const CrossEdge c = edges[e];
      w.next_x[c.a] += sx[other + c.b];
      w.next_y[c.a] += sy[other + c.b];
      ++w.next_n[c.a];
    }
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
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t count = w.prev_n[i] + w.next_n[i];
      const float x = sx[base + i], y = sy[base + i];
      if (count == 0) {
        dx[base + i] = x;
        dy[base + i] = y;
        continue;
      }
      const float inv = 1.0f / float(count);
      dx[base + i] = x + weight * ((w.prev_x[i] + w.next_x[i]) * inv - x);
      dy[base + i] = y + weight * ((w.prev_y[i] + w.next_y[i]) * inv - y);
    }
  }
}

}  // namespace breakwave
