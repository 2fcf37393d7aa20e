// The world around the wave as the ground and ocean passes build it: the ocean's sheet over
// the bed (what its shader needs to find the bed), and the ground split into what is drawn
// first and what only the wave's footprint can show.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "frame_context.hpp"
#include "ground_pass.hpp"
#include "ocean_pass.hpp"

namespace breakwave::engine::detail {
namespace {

// A beach: flat bed, a slope through still water at 0.5, dry land; the wave from x = 0.5.
struct Beach {
  std::vector<Vec2f> profile = {{0, 0}, {2, 0}, {4, 1}, {5, 2}};
  GroundDesc ground;
  Beach() {
    ground.profile = profile;
    ground.z_min = 0.0f;
    ground.z_max = 2.0f;
    ground.surroundings = true;
    ground.still_water_y = 0.5f;
    ground.ocean_inner_x = 0.5f;
    ground.wave_height = 0.1f;
    ground.reach = 1000.0f;
  }
  float sheet() const { return sheet_level(ground); }
  float shoreline() const {
    return 2.0f + 2.0f * sheet();
  }  // where the slope y = (x - 2) / 2 crosses it
};

// The continued bed's height under x (flat beyond the profile's ends).
float bed_height(const std::vector<Vec2f>& p, float x) {
  if (x <= p.front().x) return p.front().y;
  for (size_t i = 1; i < p.size(); ++i)
    if (x <= p[i].x)
      return p[i - 1].y + (p[i].y - p[i - 1].y) * (x - p[i - 1].x) / (p[i].x - p[i - 1].x);
  return p.back().y;
}

TEST(WorldPasses, SplitBedAddsTheCrossingAndTheCut) {
  const std::vector<Vec2f> bed = {{-10, -2}, {0, -2}, {10, 3}};
  const std::vector<Vec2f> s = split_bed(bed, 0.0f, -5.0f);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_FLOAT_EQ(s[1].x, -5.0f);
  EXPECT_FLOAT_EQ(s[1].y, -2.0f);
  EXPECT_FLOAT_EQ(s[3].x, 4.0f);
  EXPECT_FLOAT_EQ(s[3].y, 0.0f);
  for (size_t i = 1; i < s.size(); ++i) {
    EXPECT_GE(s[i].x, s[i - 1].x);
    EXPECT_GE((s[i - 1].y - 0.0f) * (s[i].y - 0.0f), 0.0f) << "a segment still crosses the level";
  }
}

TEST(WorldPasses, SeeThroughDistanceIsWhereTheLeastAbsorbedLightFallsTo1In256) {
  const float d = see_through_distance({2.2f, 0.6f, 0.35f});
  EXPECT_NEAR(std::exp(-0.35f * d / 1.25f), 1.0f / 256.0f, 1e-6f);
  EXPECT_TRUE(std::isinf(see_through_distance({2.2f, 0.0f, 0.35f})));
}

TEST(WorldPasses, OceanSheetCoversTheWetBedOutsideTheFootprintAndCarriesIt) {
  const Beach b;
  const std::vector<Vec2f> bed = world_bed(b.ground);
  const std::vector<float> x = widening_breaks(0.5f, 5.0f, 2.0f, 1000.0f, 4);
  const std::vector<float> z = widening_breaks(0.0f, 2.0f, 2.0f, 1000.0f, 4);
  std::vector<OceanVertex> v;
  std::vector<uint32_t> idx;
  build_ocean_sheet(bed, x, z, b.sheet(), 0.5f, 0.0f, 2.0f, v, idx);
  ASSERT_FALSE(idx.empty());
  float max_x = -1e30f;
  size_t offshore = 0, beside = 0;
  for (size_t t = 0; t < idx.size(); t += 3) {
    const OceanVertex &p = v[idx[t]], &q = v[idx[t + 1]], &r = v[idx[t + 2]];
    const float cx = (p.px + q.px + r.px) / 3.0f, cz = (p.pz + q.pz + r.pz) / 3.0f;
    EXPECT_FALSE(cx > 0.5f && cz > 0.0f && cz < 2.0f) << "under the wave at " << cx << ", " << cz;
    EXPECT_LT(bed_height(b.profile, cx), b.sheet()) << "over land at x = " << cx;
    offshore += cx < 0.5f ? 1 : 0;
    beside += cx > 0.5f && cz > 2.0f ? 1 : 0;
    for (const OceanVertex* o : {&p, &q, &r}) {
      max_x = std::max(max_x, o->px);
      EXPECT_FLOAT_EQ(o->py, b.sheet());
      EXPECT_NEAR(o->depth, b.sheet() - bed_height(b.profile, o->px), 1e-4f);
      // One segment per cell: its ends hold the cell, its slope is the bed's there.
      EXPECT_FLOAT_EQ(o->slope, p.slope);
      EXPECT_LE(o->x_lo, cx);
      EXPECT_GE(o->x_hi, cx);
    }
    const float h = 1e-3f;
    EXPECT_NEAR(p.slope, (bed_height(b.profile, cx + h) - bed_height(b.profile, cx - h)) / (2 * h),
                1e-2f);
  }
  EXPECT_NEAR(max_x, b.shoreline(), 1e-4f) << "the sheet ends where the ground rises out of it";
  EXPECT_GT(offshore, 0u);
  EXPECT_GT(beside, 0u);
  // A cell on the flat bed next to the slope knows the slope beyond its segment's end.
  bool found = false;
  for (const OceanVertex& o : v)
    if (o.slope == 0.0f && o.x_hi == 2.0f) {
      EXPECT_FLOAT_EQ(o.slope_hi, 0.5f);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(WorldPasses, OceanSheetSeesAWallAsSteep) {
  const std::vector<Vec2f> bed = {{-100, -1}, {2, -1}, {2, 1}, {100, 1}};  // a wharf
  const std::vector<float> x = {-100, 0, 2, 100}, z = {-1, 0, 1};
  std::vector<OceanVertex> v;
  std::vector<uint32_t> idx;
  build_ocean_sheet(bed, x, z, 0.0f, 50.0f, 0.0f, 1.0f, v, idx);
  ASSERT_FALSE(idx.empty());
  size_t at_wall = 0;
  for (const OceanVertex& o : v) {
    EXPECT_LE(o.px, 2.0f);
    EXPECT_FLOAT_EQ(o.depth, 1.0f);
    if (o.x_hi == 2.0f) {
      EXPECT_FLOAT_EQ(o.slope_hi, kWallSlope);
      ++at_wall;
    }
  }
  EXPECT_GT(at_wall, 0u);
}

TEST(WorldPasses, GroundUnderTheSheetAwayFromTheWaveIsDrawnAfterTheOcean) {
  const Beach b;
  const float near = 3.0f;
  const WorldGround w = build_world_ground(b.ground, near);
  ASSERT_FALSE(w.shown.indices.empty());
  ASSERT_FALSE(w.under_sheet.indices.empty());
  auto centre = [](const GroundMesh& m, size_t t) {
    glm::vec3 c(0.0f);
    for (size_t k = 0; k < 3; ++k) {
      const GroundVertex& g = m.vertices[m.indices[t + k]];
      c += glm::vec3(g.px, g.py, g.pz) / 3.0f;
    }
    return c;
  };
  auto is_near = [&](glm::vec3 c) { return c.x > 0.5f - near && c.z > -near && c.z < 2.0f + near; };
  size_t dry_beside = 0;
  for (size_t t = 0; t < w.shown.indices.size(); t += 3) {
    const glm::vec3 c = centre(w.shown, t);
    EXPECT_TRUE(c.y > b.sheet() || is_near(c)) << "wet and far at " << c.x << ", " << c.z;
    dry_beside += c.y > b.sheet() && c.z > 2.0f + near ? 1 : 0;
  }
  EXPECT_GT(dry_beside, 0u) << "the beach runs on beyond the slab";
  for (size_t t = 0; t < w.under_sheet.indices.size(); t += 3) {
    const glm::vec3 c = centre(w.under_sheet, t);
    for (size_t k = 0; k < 3; ++k)
      EXPECT_LE(w.under_sheet.vertices[w.under_sheet.indices[t + k]].py, b.sheet());
    EXPECT_FALSE(is_near(c)) << "near the wave at " << c.x << ", " << c.z;
  }
  EXPECT_FLOAT_EQ(w.footprint[0].x, 0.5f);
  EXPECT_NEAR(w.footprint[1].x, b.shoreline(), 1e-4f);
  EXPECT_FLOAT_EQ(w.footprint[0].z, 0.0f);
  EXPECT_FLOAT_EQ(w.footprint[1].z, 2.0f);
}

// The rectangles the passes scissor or copy by (the bed under the ocean, the scene behind
// the water): a box's projection, grown by the margin and clamped; nothing behind the eye.
TEST(ScreenRect, HoldsTheBoxsProjection) {
  FrameContext f;
  f.width = 200;
  f.height = 100;
  f.near_plane = 0.1f;
  f.view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
  f.proj = glm::perspective(1.0f, 2.0f, f.near_plane, 100.0f);
  f.view_proj = f.proj * f.view;
  const glm::vec3 lo(-1, -1, -1), hi(1, 1, 1);
  const std::optional<ScreenRect> r = screen_rect(f, lo, hi, 0.0f);
  ASSERT_TRUE(r.has_value());
  EXPECT_FLOAT_EQ(r->nearest, 9.0f);  // the face at z = 1, 9 m from the eye
  // The near face's corners project to 100 +- 100 / (2 tan(0.5) 9) * 1 px across (x, with
  // the aspect 2) and 50 +- 50 / (tan(0.5) 9) up.
  const float half_x = 100.0f / (2.0f * std::tan(0.5f) * 9.0f),
              half_y = 50.0f / (std::tan(0.5f) * 9.0f);
  EXPECT_EQ(r->x0, static_cast<int>(std::floor(100.0f - half_x)));
  EXPECT_EQ(r->x1, static_cast<int>(std::ceil(100.0f + half_x)));
  EXPECT_EQ(r->y0, static_cast<int>(std::floor(50.0f - half_y)));
  EXPECT_EQ(r->y1, static_cast<int>(std::ceil(50.0f + half_y)));
  const std::optional<ScreenRect> grown = screen_rect(f, lo, hi, 5.0f);
  ASSERT_TRUE(grown.has_value());
  EXPECT_EQ(grown->x0, static_cast<int>(std::floor(100.0f - half_x - 5.0f)));
  EXPECT_EQ(grown->y1, static_cast<int>(std::ceil(50.0f + half_y + 5.0f)));
  const std::optional<ScreenRect> wide = screen_rect(f, lo, hi, 1000.0f);  // clamped to the frame
  ASSERT_TRUE(wide.has_value());
  EXPECT_EQ(wide->x0, 0);
  EXPECT_EQ(wide->y0, 0);
  EXPECT_EQ(wide->x1, 200);
  EXPECT_EQ(wide->y1, 100);
  const std::optional<ScreenRect> aside =
      screen_rect(f, lo + glm::vec3(50, 0, 0), hi + glm::vec3(50, 0, 0), 0.0f);
  ASSERT_TRUE(aside.has_value());
  EXPECT_TRUE(aside->empty()) << "off the screen";
  EXPECT_FALSE(screen_rect(f, glm::vec3(-1, -1, 5), glm::vec3(1, 1, 12), 0.0f).has_value())
      << "a corner behind the eye";
}

}  // namespace
}  // namespace breakwave::engine::detail
