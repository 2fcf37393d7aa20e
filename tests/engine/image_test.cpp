// Image tests: the renderer's output for fixed frames, against golden PNGs and against
// what must be where (sky above, ground on the dry beach, water over the flume).
#include <gtest/gtest.h>

#include "render_fixture.hpp"

namespace breakwave::engine::test {
namespace {

// Tolerance: llvmpipe is deterministic on one machine, but another Mesa or CPU may round
// differently, so allow small per-channel differences on a small share of pixels.
constexpr int kThreshold = 12;
constexpr double kAllowedFraction = 0.01;

struct Rgb {
  float r, g, b;
  float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
};
Rgb at(const Image& image, int column, int row) {
  const uint8_t* p = image.pixel(column, row);
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
}

TEST(EngineImage, SyntheticBeachMatchesGolden) {
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  Image image;
  ASSERT_TRUE(f.render(0.8, image).ok());
  EXPECT_EQ(check_golden(image, "synthetic_beach", kThreshold, kAllowedFraction), "");
}

TEST(EngineImage, LeanPathMatchesGolden) {
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  f.renderer->toggles().refraction = false;
  Image image;
  ASSERT_TRUE(f.render(0.8, image).ok());
  EXPECT_EQ(check_golden(image, "synthetic_beach_lean", kThreshold, kAllowedFraction), "");
}

TEST(EngineImage, SkyGroundAndWaterWhereExpected) {
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  Image image;
  ASSERT_TRUE(f.render(0.8, image).ok());

  // Sky: the top row centre is above everything in this view; bright and blue.
  const Rgb sky = at(image, kWidth / 2, 2);
  EXPECT_GT(sky.b, sky.r) << "sky should be blue";
  EXPECT_GT(sky.luminance(), 0.4f);

  // Ground: the dry beach beyond the shoreline, sand: red over blue.
  int col = 0, row = 0;
  ASSERT_TRUE(f.project({f.wave.x_max - 0.05f, 0.08f, 1.0f}, col, row));
  const Rgb sand = at(image, col, row);
  EXPECT_GT(sand.r, sand.b + 0.1f) << "pixel " << col << "," << row << " should be sand";

  // Water: deep water near the paddle end, behind the crest: dark, blue-green, no sand.
  ASSERT_TRUE(f.project({f.wave.x_min + 0.2f, 0.0f, 1.0f}, col, row));
  const Rgb water = at(image, col, row);
  EXPECT_GT(water.b, water.r) << "pixel " << col << "," << row << " should be water";
  EXPECT_LT(water.luminance(), sky.luminance()) << "water should be darker than the sky";
}

TEST(EngineImage, SprayDrawsOverTheCrest) {
  // The same frame with and without spray must differ, and only by whitening pixels.
  RenderFixture with(test_settings());
  ASSERT_TRUE(with.error.empty()) << with.error;
  Image a, b;
  ASSERT_TRUE(with.render(0.8, a).ok());
  with.renderer->toggles().spray = false;
  ASSERT_TRUE(with.render(0.8, b).ok());
  int brighter = 0, darker = 0;
  for (size_t p = 0; p < a.rgba.size(); p += 4) {
    const int sum_a = a.rgba[p] + a.rgba[p + 1] + a.rgba[p + 2];
    const int sum_b = b.rgba[p] + b.rgba[p + 1] + b.rgba[p + 2];
    brighter += sum_a > sum_b + 6 ? 1 : 0;
    darker += sum_a + 6 < sum_b ? 1 : 0;
  }
  EXPECT_GT(brighter, 100);
  EXPECT_EQ(darker, 0);
}

TEST(EngineImage, NearestFirstUploadDrawsTheSamePicture) {
  // The camera looks from +z, the synthetic grid runs along +z: the eye-aware upload
  // reverses the triangles, and the depth test must give the same picture.
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  Image as_given, nearest_first;
  ASSERT_TRUE(f.render(0.8, as_given).ok());
  f.renderer->upload(f.geometry, f.camera.eye());
  f.renderer->draw(f.camera);
  ASSERT_TRUE(f.renderer->read_pixels(nearest_first).ok());
  Result<ImageComparison> cmp = compare_images(as_given, nearest_first, 2);
  ASSERT_TRUE(cmp.ok());
  EXPECT_LT(cmp->fraction_over, 0.001) << "largest difference " << cmp->max_difference;
  EXPECT_NE(as_given.rgba.size(), 0u);
}

TEST(EngineImage, RenderingIsDeterministic) {
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  Image a, b;
  ASSERT_TRUE(f.render(1.3, a).ok());
  ASSERT_TRUE(f.render(0.2, b).ok());  // something else in between
  ASSERT_TRUE(f.render(1.3, b).ok());
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(EngineImage, ResizeChangesTheOutputSize) {
  RenderFixture f(test_settings());
  ASSERT_TRUE(f.error.empty()) << f.error;
  ASSERT_TRUE(f.renderer->resize(64, 48).ok());
  Image image;
  ASSERT_TRUE(f.render(0.0, image).ok());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  EXPECT_EQ(f.renderer->resize(0, 10).code(), StatusCode::invalid_argument);
  EXPECT_EQ(f.renderer->set_ground({{}, 1.0f, 1.0f, 0.0f}).code(), StatusCode::invalid_argument);
}

}  // namespace
}  // namespace breakwave::engine::test
