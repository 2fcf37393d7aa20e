// Which lines a view needs: distance thinning and frustum culling of line pairs, giving the
// built lines and the strips between them (the first step of begin_build, build_plan.cpp).
#include <algorithm>
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

// True when the box [lo, hi] lies wholly outside one plane of the clip volume of `m`.
bool box_outside_frustum(const std::array<float, 16>& m, const float lo[3], const float hi[3]) {
  float clip[8][4];
  for (int c = 0; c < 8; ++c) {
    const float x = c & 1 ? hi[0] : lo[0], y = c & 2 ? hi[1] : lo[1], z = c & 4 ? hi[2] : lo[2];
    for (int r = 0; r < 4; ++r) clip[c][r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      bool all_out = true;
      for (int c = 0; c < 8 && all_out; ++c) all_out = sign * clip[c][axis] > clip[c][3];
      if (all_out) return true;
    }
  return false;
}

// The line stride at distance d: 1 nearer than `start`, then 2, 4, ... per doubling.
uint32_t thinning_stride(float d, const LodSettings& lod) {
  if (!(lod.thinning_distance > 0) || !(d >= lod.thinning_distance)) return 1;
  uint32_t stride = 2;
  for (float r = d / lod.thinning_distance; r >= 2.0f && stride < lod.max_thinning; r *= 0.5f)
    stride *= 2;
  return std::min(stride, lod.max_thinning);
}

}  // namespace

void WaveInstance::Impl::choose_lines(const View& view) {
  Impl& m = *this;
  const uint32_t n = m.settings.lines;
  const auto box_of = [&](uint32_t line) { return m.frame_box[m.sampler.frame(line)]; };

  // Thinning: candidate lines, each stride chosen by the distance to the line's middle.
  uint32_t nc = 0;
  for (uint32_t k = 0;;) {
    m.candidates[nc++] = k;
    if (k + 1 >= n) break;
    const Box2 b = box_of(k);
    const float xm = 0.5f * (b.x0 + b.x1), ym = 0.5f * (b.y0 + b.y1);
    float dx = xm - view.eye[0], dy = ym - view.eye[1], dz = float(k) * m.z_step - view.eye[2];
    if (m.placed) {  // the line's middle in world space
      dx = m.line_world[k].world_x(xm) - view.eye[0];
      dy = ym + m.world_y - view.eye[1];
      dz = m.line_world[k].world_z(xm) - view.eye[2];
    }
    k = std::min(n - 1,
                 k + thinning_stride(std::sqrt(dx * dx + dy * dy + dz * dz), m.settings.lod));
  }
  // Frustum culling of candidate pairs (a single line when there is only one).
  const auto visible = [&](uint32_t a, uint32_t b) {
    if (!view.cull) return true;
    const Box2 ba = box_of(a), bb = box_of(b);
    if (!m.placed) {
      const float lo[3] = {std::min(ba.x0, bb.x0), std::min(ba.y0, bb.y0), float(a) * m.z_step};
      const float hi[3] = {std::max(ba.x1, bb.x1), std::max(ba.y1, bb.y1), float(b) * m.z_step};
      return !box_outside_frustum(view.view_projection, lo, hi);
    }
    // World box of the two lines' ends (the strip's triangles lie in their vertices' hull).
    float lo[3] = {INFINITY, std::min(ba.y0, bb.y0) + m.world_y, INFINITY};
    float hi[3] = {-INFINITY, std::max(ba.y1, bb.y1) + m.world_y, -INFINITY};
    for (const auto& [k, x] : {std::pair{a, ba.x0}, {a, ba.x1}, {b, bb.x0}, {b, bb.x1}}) {
      const float wx = m.line_world[k].world_x(x), wz = m.line_world[k].world_z(x);
      lo[0] = std::min(lo[0], wx), hi[0] = std::max(hi[0], wx);
      lo[2] = std::min(lo[2], wz), hi[2] = std::max(hi[2], wz);
    }
    return !box_outside_frustum(view.view_projection, lo, hi);
  };
  const uint32_t pairs = nc - 1;
  for (uint32_t j = 0; j < pairs; ++j)
    m.pair_visible[j] = visible(m.candidates[j], m.candidates[j + 1]);

  m.built_count = m.strip_count = 0;
  if (nc == 1) {
    if (visible(0, 0)) {
      m.built[0] = 0;
      m.strip_after[0] = -1;
      m.built_count = 1;
    }
  } else {
    for (uint32_t j = 0; j < nc; ++j) {
      const bool left = j > 0 && m.pair_visible[j - 1], right = j < pairs && m.pair_visible[j];
      if (!left && !right) continue;
      const uint32_t b = m.built_count++;
      m.built[b] = m.candidates[j];
      m.strip_after[b] = -1;
      if (left) {  // candidates j-1 and j are both built and adjacent in the built list
        m.strip_after[b - 1] = int32_t(m.strip_count);
        m.strip_first[m.strip_count++] = b - 1;
      }
    }
  }
}

}  // namespace breakwave
