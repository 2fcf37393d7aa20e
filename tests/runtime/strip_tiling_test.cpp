// The instance's strip tiling (the x merge for clean starts and ends, the strip cache, the
// same-frame quads) gives exactly the triangles tile_strip gives for the two outlines: the
// shortcuts are only allowed where the F = 1 partition and eq. (12) have nothing to choose.
#include <gtest/gtest.h>

#include <vector>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"
#include "tiling.hpp"

namespace breakwave {
namespace {

// True when some vertex is not clean (a vertical line through it meets the outline again).
bool has_lip(const std::vector<Vec2f>& p) {
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i].x < p[i - 1].x) return true;
  return false;
}

TEST(StripTiling, InstanceStripsEqualTileStrip) {
  WaveSettings s = default_wave_settings();
  s.lines = 48;
  s.smoothing.passes = 0;  // vertex positions are then the outlines themselves
  auto w = testing::make_instance(testing::make_synthetic_asset(), s);
  ASSERT_TRUE(w);
  FrameGeometry g;
  View view;
  view.cull = false;
  TilingScratch scratch;
  std::vector<uint32_t> tri;
  std::vector<CrossEdge> edges;
  uint32_t lip_strips = 0, plain_strips = 0, lip_to_plain = 0;
  for (int f = 0; f < 300; ++f) {
    ASSERT_TRUE(w->advance(1.0 / 30).ok());
    ASSERT_TRUE(w->build(view, g).ok());
    // Lines are the runs of equal z, in order; strip k joins lines k and k + 1.
    std::vector<std::vector<Vec2f>> line(1);
    std::vector<uint32_t> base{0};
    for (size_t v = 0; v < g.vertices.size(); ++v) {
      if (v > 0 && g.vertices[v].pz != g.vertices[v - 1].pz)
        line.emplace_back(), base.push_back(uint32_t(v));
      line.back().push_back({g.vertices[v].px, g.vertices[v].py});
    }
    ASSERT_EQ(line.size(), s.lines);
    size_t at = 0;
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      const std::vector<Vec2f>& a = line[k];
      const std::vector<Vec2f>& b = line[k + 1];
      const uint32_t n = strip_triangle_count(a.size(), b.size());
      tri.assign(3 * size_t(n), 0);
      edges.assign(strip_edge_count(a.size(), b.size()), {});
      tile_strip(a, b, base[k], base[k + 1], TilingOptions{s.tiling_weights, true}, scratch,
                 tri.data(), edges.data());
      ASSERT_LE(at + tri.size(), g.indices.size());
      for (size_t i = 0; i < tri.size(); ++i)
        ASSERT_EQ(g.indices[at + i], tri[i]) << "frame " << f << " strip " << k << " index " << i;
      at += tri.size();
      const bool la = has_lip(a), lb = has_lip(b);
      lip_strips += la && lb;
      plain_strips += !la && !lb;
      lip_to_plain += la != lb;
    }
    ASSERT_EQ(at, g.indices.size());
  }
  // Every path was taken: both outlines with a lip, neither, and a lip on one side only.
  EXPECT_GT(lip_strips, 100u);
  EXPECT_GT(plain_strips, 100u);
  EXPECT_GT(lip_to_plain, 10u);
}

}  // namespace
}  // namespace breakwave
