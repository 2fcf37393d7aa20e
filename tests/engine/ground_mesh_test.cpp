// The ground mesh extruded from a 2D profile.
#include "ground_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

namespace breakwave::engine::detail {
namespace {

TEST(GroundMesh, QuadPerSegmentWithOutwardNormals) {
  // A wharf: floor along +x, then a wall up, then the deck.
  const std::vector<Vec2f> profile = {{0, -1}, {2, -1}, {2, 0.5f}, {3, 0.5f}};
  std::vector<GroundVertex> v;
  std::vector<uint32_t> idx;
  build_ground_mesh(profile, 2.0f, -1.0f, 4.0f, v, idx);
  ASSERT_EQ(v.size(), 12u);
  ASSERT_EQ(idx.size(), 18u);
  // Floor faces up, wall faces the water (-x), deck faces up.
  EXPECT_FLOAT_EQ(v[0].ny, 1.0f);
  EXPECT_FLOAT_EQ(v[4].nx, -1.0f);
  EXPECT_FLOAT_EQ(v[8].ny, 1.0f);
  // World scale applies to x and y, not to the z extent the caller gives.
  EXPECT_FLOAT_EQ(v[1].px, 4.0f);
  EXPECT_FLOAT_EQ(v[1].py, -2.0f);
  EXPECT_FLOAT_EQ(v[2].pz, 4.0f);
  EXPECT_FLOAT_EQ(v[0].pz, -1.0f);
  for (uint32_t i : idx) EXPECT_LT(i, v.size());
}

TEST(GroundMesh, SmoothNormalsBlendGentleBendsOnTheDryShoreOnly) {
  // Under water a 1:5 beach, then above y = 0 a short 1:2 berm, a 1:10 face and a wharf-like wall.
  const std::vector<Vec2f> p = {{-5, -2}, {0, -1}, {5, 0}, {6, 0.5f}, {16, 1.5f}, {16, 3}, {20, 3}};
  const std::vector<Vec2f> n = smooth_normals(p, 0.0f);
  ASSERT_EQ(n.size(), p.size());
  EXPECT_EQ(n[0], Vec2f{});  // the ends
  EXPECT_EQ(n[6], Vec2f{});
  EXPECT_EQ(n[1], Vec2f{});  // under water (y <= 0): each segment its own, as the ocean shades it
  EXPECT_EQ(n[2], Vec2f{});
  // The berm's ends: the normal of the chord between the neighbours, so the berm is shaded
  // between its neighbours' slopes, not as a steep face of its own.
  EXPECT_NEAR(n[3].x, -(1.5f - 0.0f) / std::hypot(11.0f, 1.5f), 1e-5f);
  EXPECT_NEAR(n[3].y, 11.0f / std::hypot(11.0f, 1.5f), 1e-5f);
  EXPECT_EQ(n[4], Vec2f{});  // the wall's foot: a corner stays sharp
  EXPECT_EQ(n[5], Vec2f{});
  // The mesh takes them: the berm's quad has the chord normal at its top end, its own at the foot.
  std::vector<GroundVertex> v;
  std::vector<uint32_t> idx;
  const float z[] = {0.0f, 1.0f};
  build_ground_mesh(std::span(p).subspan(2, 2), 1.0f, z, v, idx, std::span(n).subspan(2, 2));
  ASSERT_EQ(v.size(), 4u);
  EXPECT_FLOAT_EQ(v[0].nx, -0.5f / std::hypot(1.0f, 0.5f));
  EXPECT_FLOAT_EQ(v[1].nx, n[3].x);
  EXPECT_FLOAT_EQ(v[2].ny, n[3].y);
}

TEST(GroundMesh, SkipsDegenerateSegmentsAndShortProfiles) {
  std::vector<GroundVertex> v;
  std::vector<uint32_t> idx;
  build_ground_mesh(std::vector<Vec2f>{{1, 1}, {1, 1}, {2, 1}}, 1.0f, 0, 1, v, idx);
  EXPECT_EQ(v.size(), 4u);
  build_ground_mesh(std::vector<Vec2f>{{1, 1}}, 1.0f, 0, 1, v, idx);
  EXPECT_TRUE(v.empty());
  EXPECT_TRUE(idx.empty());
}

}  // namespace
}  // namespace breakwave::engine::detail

namespace breakwave::engine::detail {
namespace {

TEST(WorldMesh, WideningBreaksReachOutAndKeepTheSlab) {
  const std::vector<float> b = widening_breaks(0.0f, 2.0f, 1.0f, 100.0f, 2);
  EXPECT_FLOAT_EQ(b.front(), -100.0f);
  EXPECT_FLOAT_EQ(b.back(), 102.0f);
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_NE(std::find(b.begin(), b.end(), 1.0f), b.end());  // the slab split in two
  EXPECT_NE(std::find(b.begin(), b.end(), 3.0f), b.end());  // first step outside: 1
}

TEST(WorldMesh, ContinuedProfileExtendsBothEndsFlat) {
  const std::vector<Vec2f> p = {{0, -1}, {2, -1}, {3, 0.5f}};
  const std::vector<Vec2f> c = continued_profile(p, 1.0f, 100.0f);
  EXPECT_FLOAT_EQ(c.front().x, -100.0f);
  EXPECT_FLOAT_EQ(c.front().y, -1.0f);
  EXPECT_FLOAT_EQ(c.back().x, 103.0f);
  EXPECT_FLOAT_EQ(c.back().y, 0.5f);
  for (size_t i = 1; i < c.size(); ++i) EXPECT_GT(c[i].x, c[i - 1].x);
}

TEST(WorldMesh, ShoreProfileKeepsTheWettedPartAndReplacesTheBerm) {
  // A flume's end: a 1:5 beach, then a 1:2 berm; the water reaches x = 7.4.
  const std::vector<Vec2f> p = {{0, -1}, {2, -1}, {7, 0}, {9, 1}};
  const float h = 0.5f;
  const std::vector<Vec2f> s = shore_profile(p, 7.4f, h);
  ASSERT_GE(s.size(), 6u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(s[i], p[i]);  // what the water sees is kept
  EXPECT_FLOAT_EQ(s[3].x, 7.4f);
  EXPECT_FLOAT_EQ(s[3].y, 0.2f);  // on the berm, where the run-up stops
  // Then a 1:10 beach face instead of the 1:2 berm, and dunes a few wave heights high.
  EXPECT_NEAR((s[4].y - s[3].y) / (s[4].x - s[3].x), 0.1f, 1e-5f);
  float top = -1e9f;
  for (size_t i = 1; i < s.size(); ++i) {
    EXPECT_GT(s[i].x, s[i - 1].x);
    EXPECT_LT(std::abs(s[i].y - s[i - 1].y), 0.55f * (s[i].x - s[i - 1].x)) << "no wall at " << i;
    top = std::max(top, s[i].y);
  }
  EXPECT_GT(top, s[3].y + 2.0f * h);
  EXPECT_LT(top, s[3].y + 6.0f * h);
  // Nothing to replace when the water reaches the profile's end (or no run-up is known).
  EXPECT_EQ(shore_profile(p, 9.5f, h), p);
  EXPECT_EQ(shore_profile(p, std::numeric_limits<float>::infinity(), h), p);
}

}  // namespace
}  // namespace breakwave::engine::detail
