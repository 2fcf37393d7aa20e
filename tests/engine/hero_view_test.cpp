// Hero views of the synthetic asset through the runtime, in the world around the wave
// (ocean, continued beach, sky): golden images of the shore and profile views (the crest view of
// this small asset sits in its spray), and no background colour below the horizon in the shore
// view. Regenerate the goldens with BREAKWAVE_UPDATE_GOLDEN=1 only after looking at the new
// pictures and the diff images.
#include <gtest/gtest.h>

#include <cmath>

#include "breakwave/engine/context.hpp"
#include "breakwave/engine/hero_views.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/engine/synthetic_wave.hpp"
#include "breakwave/wave_instance.hpp"
#include "render_fixture.hpp"
#include "sky_pass.hpp"

namespace breakwave::engine::test {
namespace {

struct HeroScene {
  std::unique_ptr<HeadlessContext> context;
  std::unique_ptr<Renderer> renderer;
  std::shared_ptr<const Asset> asset;
  WaveInstancePtr wave;
  FrameGeometry geometry;
  WaveLandmarks landmarks;
  std::string error;

  explicit HeroScene(bool surroundings) {
    Result<std::unique_ptr<HeadlessContext>> c = HeadlessContext::create();
    if (!c) {
      fail(c.status());
      return;
    }
    context = std::move(c.value());
    Result<std::unique_ptr<Renderer>> r = Renderer::create(test_settings());
    if (!r) {
      fail(r.status());
      return;
    }
    renderer = std::move(r.value());
    Result<std::shared_ptr<const Asset>> a = Asset::from_data(synthetic_asset(SyntheticWave{}));
    if (!a) {
      fail(a.status());
      return;
    }
    asset = a.value();
    WaveSettings settings = default_wave_settings();
    settings.seed = 7;
    settings.lines = 64;
    settings.world_scale = 8.0f;  // a 1.2 m synthetic crest
    Result<WaveInstancePtr> w = WaveInstance::create(asset, settings);
    if (!w) {
      fail(w.status());
      return;
    }
    wave = std::move(w.value());
    View all;
    all.cull = false;
    if (Status s = wave->build(all, geometry); !s.ok()) {
      fail(s);
      return;
    }
    landmarks = wave_landmarks(*asset, settings.world_scale, geometry);
    GroundDesc ground = world_ground(*asset, settings.world_scale, landmarks);
    ground.surroundings = surroundings;
    if (Status s = renderer->set_ground(ground); !s.ok()) {
      fail(s);
      return;
    }
    for (int i = 0; i < 30; ++i)
      if (Status s = wave->advance(1.0 / 60.0); !s.ok()) {
        fail(s);
        return;
      }
  }
  void fail(const Status& s) { error = s.message(); }

  Status render(HeroView view, Image& out, OrbitCamera* used = nullptr) {
    const OrbitCamera camera = hero_camera(view, landmarks);
    if (used) *used = camera;
    if (Status s = wave->build(make_view(camera, float(kWidth) / float(kHeight)), geometry);
        !s.ok())
      return s;
    renderer->upload(geometry, camera.eye());
    renderer->draw(camera);
    renderer->finish();
    return renderer->read_pixels(out);
  }
};

// Pixels below the horizon (rows under the horizon's row, which is level for a camera
// without roll) that have exactly the clear colour, the sky's flat lower part.
int background_below_horizon(const Image& image, const OrbitCamera& camera) {
  const glm::vec3 eye = camera.eye();
  const glm::vec3 forward = glm::normalize(camera.target - eye);
  const glm::vec3 level = glm::normalize(glm::vec3(forward.x, 0.0f, forward.z));
  const glm::vec4 clip = camera.projection(float(kWidth) / float(kHeight)) * camera.view() *
                         glm::vec4(eye + 1.0e6f * level, 1.0f);
  const float horizon_row = (0.5f - 0.5f * clip.y / clip.w) * kHeight;
  const auto clear = [](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
  const int r = clear(detail::kSkyBelow.x), g = clear(detail::kSkyBelow.y),
            b = clear(detail::kSkyBelow.z);
  int count = 0;
  for (int row = static_cast<int>(std::ceil(horizon_row)) + 1; row < kHeight; ++row)
    for (int col = 0; col < kWidth; ++col) {
      const uint8_t* p = image.pixel(col, row);
      count +=
          std::abs(p[0] - r) <= 1 && std::abs(p[1] - g) <= 1 && std::abs(p[2] - b) <= 1 ? 1 : 0;
    }
  return count;
}

TEST(EngineHeroView, ShoreViewMatchesGolden) {
  HeroScene scene(true);
  ASSERT_TRUE(scene.error.empty()) << scene.error;
  Image image;
  ASSERT_TRUE(scene.render(HeroView::shore, image).ok());
  EXPECT_EQ(check_golden(image, "hero_shore", 12, 0.01), "");
}

TEST(EngineHeroView, ProfileViewMatchesGolden) {
  HeroScene scene(true);
  ASSERT_TRUE(scene.error.empty()) << scene.error;
  Image image;
  ASSERT_TRUE(scene.render(HeroView::profile, image).ok());
  EXPECT_EQ(check_golden(image, "hero_profile", 12, 0.01), "");
}

TEST(EngineHeroView, NoBackgroundBelowTheHorizonInTheShoreView) {
  HeroScene scene(true);
  ASSERT_TRUE(scene.error.empty()) << scene.error;
  Image image;
  OrbitCamera camera;
  ASSERT_TRUE(scene.render(HeroView::shore, image, &camera).ok());
  EXPECT_EQ(background_below_horizon(image, camera), 0);

  // The check can fail: without the world around the wave the background shows there.
  HeroScene bare(false);
  ASSERT_TRUE(bare.error.empty()) << bare.error;
  ASSERT_TRUE(bare.render(HeroView::shore, image, &camera).ok());
  EXPECT_GT(background_below_horizon(image, camera), kWidth);
}

// Pixels where `with` is near the spray's colour (white) and `without` is not: each channel
// at least 170, and moved at least a quarter of the way from `without` towards white in
// every channel (a soft sprite over the bright sky moves it less than over water).
int spray_pixels(const Image& with, const Image& without) {
  int count = 0;
  for (int row = 0; row < kHeight; ++row)
    for (int col = 0; col < kWidth; ++col) {
      const uint8_t* a = with.pixel(col, row);
      const uint8_t* b = without.pixel(col, row);
      bool spray = true;
      for (int c = 0; c < 3; ++c)
        spray = spray && a[c] >= 170 && 4 * (a[c] - b[c]) >= 255 - b[c] && a[c] > b[c];
      count += spray ? 1 : 0;
    }
  return count;
}

TEST(EngineHeroView, SyntheticAssetThrowsSprayThatIsDrawn) {
  HeroScene scene(true);
  ASSERT_TRUE(scene.error.empty()) << scene.error;
  Image with, without;
  ASSERT_TRUE(scene.render(HeroView::shore, with).ok());
  // The runtime's stateless spray rules give births on the synthetic asset...
  ASSERT_GT(scene.geometry.sprites.size(), 50u);
  // ...and the spray pass draws them: white where the same frame without spray is not.
  scene.renderer->toggles().spray = false;
  ASSERT_TRUE(scene.render(HeroView::shore, without).ok());
  const int drawn = spray_pixels(with, without);
  EXPECT_GT(drawn, 100) << "spray sprites should show as white pixels over the crest";
  // The measure can fail: two frames without spray have no spray pixels.
  EXPECT_EQ(spray_pixels(without, without), 0);
}

}  // namespace
}  // namespace breakwave::engine::test
