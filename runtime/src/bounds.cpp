// Bounds of the surface in world space, and the flume-to-world map of a point off the lines.
// Every vertex a build writes lies in current_box() in the flume frame: the union of the lines'
// outline boxes, grown by a margin for the smoothing (which moves vertices off their outline,
// measured at most 0.7 mm past the union on the synthetic beach at 256 lines, against a margin
// of weight x passes x the longest outline edge, 10 mm there), into which smoothing clamps so
// that the promise holds for any asset. Flume x maps to world x and z monotonically along each
// line, so flume x maps to world x and z monotonically along each line, so the box of each
// line's two ends at the box's x0 and x1 holds the line's vertices; the strips' triangles lie
// in the hull of their vertices.
#include <algorithm>
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

void WaveInstance::Impl::sprites_to_world(FrameGeometry& out) const {
  for (uint32_t b = 0; b < built_count; ++b) {
    const LineFrame l = line_world[built[b]];
    const float z0 = line_z(b), y0 = world_y;
    SpraySprite* s = out.sprites.data() + sprite_base[b];
    for (uint32_t i = 0; i < sprite_count[b]; ++i) {
      const float x = s[i].x, dz = s[i].z - z0;  // along T = (-N.z, N.x)
      s[i].x = l.world_x(x) - dz * l.nz, s[i].y += y0, s[i].z = l.world_z(x) + dz * l.nx;
    }
  }
}

namespace {

Box2 grown(Box2 b, float margin, bool tapered, float level) {
  b = {b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin};
  if (tapered) b.y0 = std::min(b.y0, level), b.y1 = std::max(b.y1, level);
  return b;
}

}  // namespace

Box2 WaveInstance::Impl::current_box() const {
  Box2 g{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (uint32_t k = 0; k < settings.lines; ++k) {
    const uint32_t f = sampler.frame(k);
    if (frame_offset[f] == frame_offset[f + 1]) continue;
    const Box2& b = frame_box[f];
    g = {std::min(g.x0, b.x0), std::min(g.y0, b.y0), std::max(g.x1, b.x1), std::max(g.y1, b.y1)};
  }
  if (!(g.x0 <= g.x1)) return {};
  return grown(g, smoothing_margin, tapered(), still_water);
}

std::array<float, 3> WaveInstance::Impl::to_world(float x, float y, float z) const {
  if (!placed) return {x, y, z};
  if (straight)
    return {placement.position[0] + heading_cos * x + heading_sin * z, y + world_y,
            placement.position[2] - heading_sin * x + heading_cos * z};
  const uint32_t n = settings.lines;
  if (n == 1) {  // along the line's tangent T = (-N.z, N.x)
    const LineFrame& l = line_world[0];
    return {l.world_x(x) - z * l.nz, y + world_y, l.world_z(x) + z * l.nx};
  }
  const float u = z / z_step;
  const uint32_t k = uint32_t(std::clamp(std::floor(u), 0.0f, float(n - 2)));
  const float f = u - float(k);
  const auto lerp = [f](float a, float b) { return a + (b - a) * f; };
  const LineFrame &a = line_world[k], &b = line_world[k + 1];
  const float ox = lerp(a.ox, b.ox), oz = lerp(a.oz, b.oz), nx = lerp(a.nx, b.nx),
              nz = lerp(a.nz, b.nz);
  return {ox + x * nx, y + world_y, oz + x * nz};
}

WorldBox WaveInstance::Impl::world_box(const Box2& g) const {
  const Impl& m = *this;
  WorldBox w;
  w.lo = {INFINITY, g.y0 + m.world_y, INFINITY};
  w.hi = {-INFINITY, g.y1 + m.world_y, -INFINITY};
  for (uint32_t k = 0; k < m.settings.lines; ++k)
    for (const float x : {g.x0, g.x1}) {
      const float wx = m.line_world[k].world_x(x), wz = m.line_world[k].world_z(x);
      w.lo[0] = std::min(w.lo[0], wx), w.hi[0] = std::max(w.hi[0], wx);
      w.lo[2] = std::min(w.lo[2], wz), w.hi[2] = std::max(w.hi[2], wz);
    }
  return w;
}

WorldBox WaveInstance::frame_bounds() const { return impl_->world_box(impl_->current_box()); }

WorldBox WaveInstance::loop_bounds() const {
  const Impl& m = *impl_;
  return m.world_box(grown(m.loop_box, m.smoothing_margin, m.tapered(), m.still_water));
}

}  // namespace breakwave
