// Image test through the real runtime: the synthetic asset expanded by WaveInstance (fixed
// seed, fixed number of steps), rendered with a fixed camera. The golden changes whenever
// the runtime's output does; regenerate it with BREAKWAVE_UPDATE_GOLDEN=1 after checking
// the new picture and the diff image.
#include <gtest/gtest.h>

#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/engine/synthetic_wave.hpp"
#include "breakwave/wave_instance.hpp"
#include "render_fixture.hpp"

namespace breakwave::engine::test {
namespace {

TEST(EngineRuntimeImage, SyntheticAssetThroughWaveInstance) {
  Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.status().message();
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create(test_settings());
  ASSERT_TRUE(renderer.ok()) << renderer.status().message();

  const SyntheticWave wave;
  Result<std::shared_ptr<const Asset>> asset = Asset::from_data(synthetic_asset(wave));
  ASSERT_TRUE(asset.ok()) << asset.status().message();
  WaveSettings settings = default_wave_settings();
  settings.seed = 7;
  settings.lines = 64;
  Result<WaveInstancePtr> instance = WaveInstance::create(asset.value(), settings);
  ASSERT_TRUE(instance.ok()) << instance.status().message();
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(instance.value()->advance(1.0 / 60.0).ok());

  FrameGeometry geometry;
  View all;
  all.cull = false;
  ASSERT_TRUE(instance.value()->build(all, geometry).ok());
  ASSERT_FALSE(geometry.indices.empty());
  glm::vec3 lo, hi;
  ASSERT_TRUE(geometry_bounds(geometry, lo, hi));
  GroundDesc ground{asset.value()->ground_profile(), 1.0f, lo.z, hi.z};
  ground.wave_height = wave.height;  // the swash edge fades over a fraction of it
  ASSERT_TRUE(renderer.value()->set_ground(ground).ok());

  OrbitCamera camera = frame_bounds(lo, hi);
  camera.distance *= 0.6f;
  renderer.value()->upload(geometry);
  renderer.value()->draw(camera);
  Image image;
  ASSERT_TRUE(renderer.value()->read_pixels(image).ok());

  // Not blank: sky above, water at the centre (the camera looks at the middle of the wave).
  const uint8_t* sky = image.pixel(kWidth / 2, 2);
  EXPECT_GT(sky[2], sky[0]);
  const uint8_t* centre = image.pixel(kWidth / 2, kHeight / 2);
  EXPECT_GT(centre[2] + centre[1], 2 * centre[0]) << "the middle of the view should be water";
  EXPECT_EQ(check_golden(image, "runtime_synthetic", 12, 0.01), "");
}

}  // namespace
}  // namespace breakwave::engine::test
