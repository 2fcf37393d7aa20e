// The ground mesh extruded from a 2D profile.
#include <gtest/gtest.h>

#include <cmath>

#include "ground_mesh.hpp"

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
