// The second smoothing pass (paper sec. 3.3): each vertex moves towards the mean of its
// nearest tiling neighbours on the two adjacent lines, so the small phase
// differences between lines do not show as ridges along z. Only the part of that move
// across its own outline is kept (the part along the outline would slide vertices along
// it, which distorts the outline where vertices are sparse, e.g. after decimation, and
// at its ends); z stays the line's.
//
// A vertex's neighbour on an adjacent line is the nearest of the vertices the tiling joins it
// to there (linked once per build by link_nearest), not their mean: a fan of many vertices
// along a curve has its mean inside the curve, which would pull sparse, e.g. decimated,
// outlines off their shape.
#include <algorithm>

#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::stage_smoothing(uint32_t pass, uint32_t begin, uint32_t end,
                                         BuildWorker::Impl& w) {
  // A pass past settings.smoothing.passes only carries the edge taper (StageLayout::passes).
  const float weight = pass < settings.smoothing.passes ? settings.smoothing.weight : 0.0f;
  const bool last = pass + 1 == stages.passes, taper = last && tapered();
  const Box2 g = surface_box;  // the bounds' promise (bounds.cpp): no vertex leaves it
  float* out_x = (pass + 1) % 2 ? qx.data() : px.data();  // level pass + 1 (see level())
  float* out_y = (pass + 1) % 2 ? qy.data() : py.data();
  float* __restrict mean_x = w.line_scratch.data();
  float* __restrict mean_y = mean_x + max_vertices;
  for (uint32_t b = begin; b < end; ++b) {
    const uint32_t n = vbase[b + 1] - vbase[b];
    if (n == 0) continue;
    const LineXY self = level(pass, b);
    // The neighbours' mean: (P + N) / 2, or the one that exists counted twice, or the vertex
    // itself (which leaves it where it is). Chosen per line, so the loops have no branches.
    LineXY lp = self, ln = self;
    const uint32_t *ip = identity.data(), *in = identity.data();
    if (prev_link[b]) lp = level(pass, b - 1), ip = prev_link[b];
    if (next_link[b]) ln = level(pass, b + 1), in = next_link[b];
    if (!prev_link[b] && next_link[b]) lp = ln, ip = in;
    if (prev_link[b] && !next_link[b]) ln = lp, in = ip;
    for (uint32_t i = 0; i < n; ++i) {  // the gathers apart, so the loop below vectorises
      mean_x[i] = (lp.x[ip[i]] + ln.x[in[i]]) * 0.5f;
      mean_y[i] = (lp.y[ip[i]] + ln.y[in[i]]) * 0.5f;
    }
    const float* __restrict x = self.x;
    const float* __restrict y = self.y;
    float* __restrict dx = out_x + vbase[b];
    float* __restrict dy = out_y + vbase[b];
    const auto move = [&](uint32_t i, uint32_t i0, uint32_t i1) {
      const float tx = x[i1] - x[i0], ty = y[i1] - y[i0], t2 = tx * tx + ty * ty;
      float mx = mean_x[i] - x[i], my = mean_y[i] - y[i];
      const bool along_ok = t2 > 0;  // no tangent (duplicate points): the vertex stays
      const float along =
          (mx * tx + my * ty) / (along_ok ? t2 : 1.0f);  // the part along the outline
      mx -= along * tx, my -= along * ty;
      const float k = along_ok ? weight : 0.0f;
      dx[i] = std::clamp(x[i] + k * mx, g.x0, g.x1);
      dy[i] = std::clamp(y[i] + k * my, g.y0, g.y1);
    };
    move(0, 0, n > 1 ? 1 : 0);  // one-sided tangents at the ends, central differences inside
    for (uint32_t i = 1; i + 1 < n; ++i) move(i, i - 1, i + 1);
    if (n > 1) move(n - 1, n - 2, n - 1);
    if (taper) {  // heights blend to still water towards the crest ends and the paddle side
      const float wz = taper_z(built[b]), x0 = frame_box[sampler.frame(built[b])].x0;
      for (uint32_t i = 0; i < n; ++i)
        dy[i] = still_water + (dy[i] - still_water) * wz * taper_x(dx[i], x0);
    }
  }
}

}  // namespace breakwave
