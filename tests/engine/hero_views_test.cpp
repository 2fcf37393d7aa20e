// The wave landmarks the hero views stand on.
#include "breakwave/engine/hero_views.hpp"

#include <gtest/gtest.h>

#include "breakwave/engine/synthetic_wave.hpp"

namespace breakwave::engine {
namespace {

// The still water is the level the asset's metadata stores (format 2.0), at world scale;
// the bake-settings text is not read, whatever its fluid boxes say.
TEST(HeroViews, StillWaterIsTheMetadataLevelAtWorldScale) {
  AssetData data = synthetic_asset(SyntheticWave{});
  data.meta.still_water_level = 0.05;
  data.meta.bake_settings = "[[fluid]]\nx = [0, 3]\ny = [0.0, 0.3]\n";
  const auto a = Asset::from_data(std::move(data)).value();
  const FrameGeometry whole;  // the unit box: only the asset's landmarks matter here
  const WaveLandmarks w = wave_landmarks(*a, 2.0f, whole);
  EXPECT_FLOAT_EQ(w.still_water_y, 0.1f);
  // The shoreline is where the beach rises through that level, shoreward of y = 0's.
  EXPECT_FLOAT_EQ(w.shore_x, 2.0f * shoreline_x(*a, 0.05f));
  EXPECT_GT(shoreline_x(*a, 0.05f), shoreline_x(*a, 0.0f));
  EXPECT_FLOAT_EQ(world_ground(*a, 2.0f, w).still_water_y, 0.1f);
}

TEST(HeroViews, RunUpEdgeIsTheOutlinesFarthestPoint) {
  AssetData data = synthetic_asset(SyntheticWave{});
  data.frames[3].outline.back().x += 0.25f;  // one frame's water runs farther up
  const float expected = data.frames[3].outline.back().x;
  const auto a = Asset::from_data(std::move(data)).value();
  EXPECT_FLOAT_EQ(run_up_edge(*a), expected);
  // The landmarks and the world's ground keep the profile up to there (in world units).
  const WaveLandmarks w = wave_landmarks(*a, 2.0f, FrameGeometry{});
  EXPECT_FLOAT_EQ(w.run_up_x, 2.0f * expected);
  EXPECT_FLOAT_EQ(world_ground(*a, 2.0f, w).run_up_x, 2.0f * expected);
}

TEST(HeroViews, PresetsLookAtTheWave) {
  WaveLandmarks w;
  w.lo = {0, -1, 0};
  w.hi = {30, 2, 60};
  w.still_water_y = 0;
  w.break_x = 25;
  w.shore_x = 28;
  w.wave_height = 1.5f;
  for (const char* name : {"overview", "shore", "crest", "profile"}) {
    const std::optional<HeroView> view = parse_hero_view(name);
    ASSERT_TRUE(view) << name;
    const OrbitCamera c = hero_camera(*view, w);
    EXPECT_GT(c.eye().y, w.still_water_y) << name << ": the eye is above the water";
    EXPECT_GT(c.far_plane, 10.0f * c.distance) << name;
  }
  EXPECT_FALSE(parse_hero_view("sideways"));
  // The shore view stands shoreward of the break and looks offshore.
  const OrbitCamera shore = hero_camera(HeroView::shore, w);
  EXPECT_GT(shore.eye().x, w.break_x);
  EXPECT_LT(shore.target.x, w.break_x);
}

}  // namespace
}  // namespace breakwave::engine
