// The tools' coast scene (breakwave-play / breakwave-bench --scene coast), through the tools'
// own set-up: both waves and the buoy are built and show in the rendered picture.
#include "coast_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "render_fixture.hpp"
#include "tool_session.hpp"

namespace breakwave::engine::test {
namespace {

constexpr int kW = 640, kH = 360;  // large enough that the buoy covers a few pixels

int largest_difference(const Image& a, const Image& b, int column, int row) {
  int d = 0;
  for (int c = 0; c < 3; ++c)
    d = std::max(d, std::abs(int(a.pixel(column, row)[c]) - int(b.pixel(column, row)[c])));
  return d;
}

// The buoy's orange (1, 0.35, 0.05) in the 7 x 7 pixels around (column, row).
bool orange_near(const Image& image, int column, int row) {
  for (int y = std::max(row - 3, 0); y <= std::min(row + 3, kH - 1); ++y)
    for (int x = std::max(column - 3, 0); x <= std::min(column + 3, kW - 1); ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (p[0] > 150 && p[0] > p[1] + 60 && p[0] > p[2] + 100) return true;
    }
  return false;
}

TEST(CoastScene, RendersBothWavesAndTheBuoy) {
  Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.status().message();
  RendererSettings settings = test_settings();
  settings.width = kW, settings.height = kH;
  Result<std::unique_ptr<Renderer>> created = Renderer::create(settings);
  ASSERT_TRUE(created.ok()) << created.status().message();
  Renderer& renderer = *created.value();

  tools::SourceOptions source;
  source.synthetic = true;
  source.lines = 64;
  source.scene = "coast";
  tools::ViewOptions view;  // overview: both waves framed
  Result<std::unique_ptr<tools::Session>> opened = tools::open_session(source, view);
  ASSERT_TRUE(opened.ok()) << opened.status().message();
  tools::Session& s = *opened.value();
  ASSERT_TRUE(s.coast);
  const tools::CoastScene& coast = *s.coast;
  ASSERT_EQ(coast.waves.size(), 2u);
  EXPECT_NE(coast.waves[0]->settings().seed, coast.waves[1]->settings().seed);
  ASSERT_TRUE(tools::place_world(renderer, s).ok());

  for (int f = 0; f < 30; ++f) ASSERT_TRUE(tools::advance(s, 1.0 / 60.0).ok());
  ASSERT_TRUE(tools::build(s, make_view(s.camera, float(kW) / float(kH))).ok());
  // Both waves are in the mesh, and the buoy's two sprites come last.
  ASSERT_FALSE(coast.parts[0].indices.empty());
  ASSERT_FALSE(coast.parts[1].indices.empty());
  EXPECT_EQ(s.geometry.indices.size(),
            coast.parts[0].indices.size() + coast.parts[1].indices.size());
  ASSERT_GE(s.geometry.sprites.size(), tools::kBuoySprites);
  const SpraySprite& body = s.geometry.sprites[s.geometry.sprites.size() - tools::kBuoySprites];
  EXPECT_GT(body.y, coast.still_water - coast.wave_height);
  EXPECT_LT(body.y, coast.still_water + 2 * coast.wave_height);

  Image picture, without_buoy, empty;
  renderer.upload(s.geometry, s.camera.eye());
  renderer.draw(s.camera);
  ASSERT_TRUE(renderer.read_pixels(picture).ok());
  FrameGeometry waves_only = s.geometry;
  waves_only.sprites.resize(waves_only.sprites.size() - tools::kBuoySprites);
  renderer.upload(waves_only, s.camera.eye());
  renderer.draw(s.camera);
  ASSERT_TRUE(renderer.read_pixels(without_buoy).ok());
  renderer.upload(FrameGeometry{});
  renderer.draw(s.camera);
  ASSERT_TRUE(renderer.read_pixels(empty).ok());
  (void)write_png(picture, std::string(BREAKWAVE_IMAGE_OUTPUT_DIR) + "/coast_scene.png");

  // Each wave shows where its box's middle lies, at the still-water level: not the empty
  // picture's background there.
  for (size_t i = 0; i < 2; ++i) {
    const WorldBox b = coast.waves[i]->loop_bounds();
    const glm::vec3 middle{0.5f * (b.lo[0] + b.hi[0]), coast.still_water,
                           0.5f * (b.lo[2] + b.hi[2])};
    int column = 0, row = 0;
    ASSERT_TRUE(project(s.camera, kW, kH, middle, column, row)) << "wave " << i;
    EXPECT_GT(largest_difference(picture, empty, column, row), 20)
        << "wave " << i << " at " << column << ", " << row;
  }
  // The buoy is orange where it floats, and only because of its sprites.
  int column = 0, row = 0;
  ASSERT_TRUE(project(s.camera, kW, kH, {body.x, body.y, body.z}, column, row));
  EXPECT_TRUE(orange_near(picture, column, row)) << column << ", " << row;
  EXPECT_FALSE(orange_near(without_buoy, column, row)) << column << ", " << row;
}

}  // namespace
}  // namespace breakwave::engine::test
