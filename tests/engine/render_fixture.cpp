// Shared set-up for the image tests.
#include "render_fixture.hpp"

#include <cstdlib>
#include <sstream>

namespace breakwave::engine::test {

RendererSettings test_settings() {
  RendererSettings s;
  s.width = kWidth;
  s.height = kHeight;
  return s;
}

RenderFixture::RenderFixture(const RendererSettings& settings) {
  Result<std::unique_ptr<HeadlessContext>> c = HeadlessContext::create();
  if (!c) {
    error = c.status().message();
    return;
  }
  context = std::move(c.value());
  Result<std::unique_ptr<Renderer>> r = Renderer::create(settings);
  if (!r) {
    error = r.status().message();
    return;
  }
  renderer = std::move(r.value());
  wave.lines = 48;
  wave.samples = 96;
  wave.sprites = 300;
  const std::vector<Vec2f> profile = synthetic_ground_profile(wave);
  GroundDesc ground{profile, 1.0f, wave.z_min, wave.z_max};
  ground.surroundings = true;  // the synthetic surface is y = 0 at rest
  ground.ocean_inner_x = wave.x_min;
  ground.wave_height = wave.height;
  if (Status s = renderer->set_ground(ground); !s.ok()) {
    error = s.message();
    return;
  }
  camera.target = {1.4f, 0.0f, 1.0f};
  camera.yaw = 0.5f;
  camera.pitch = 0.38f;
  camera.distance = 3.6f;
  camera.near_plane = 0.05f;
  camera.far_plane = 100.0f;
}

Status RenderFixture::render(double t, Image& out) {
  make_synthetic_frame(wave, t, geometry);
  renderer->upload(geometry);
  renderer->draw(camera);
  renderer->finish();
  return renderer->read_pixels(out);
}

bool RenderFixture::project(const glm::vec3& world, int& column, int& row) const {
  return test::project(camera, kWidth, kHeight, world, column, row);
}

bool project(const OrbitCamera& camera, int width, int height, const glm::vec3& world, int& column,
             int& row) {
  const glm::vec4 clip =
      camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(world, 1.0f);
  if (clip.w <= 0.0f) return false;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  column = static_cast<int>((ndc.x * 0.5f + 0.5f) * float(width));
  row = static_cast<int>((0.5f - ndc.y * 0.5f) * float(height));
  return column >= 0 && column < width && row >= 0 && row < height;
}

std::string check_golden(const Image& image, const std::string& name, int threshold,
                         double allowed_fraction) {
  const std::string golden_path = std::string(BREAKWAVE_GOLDEN_DIR) + "/" + name + ".png";
  const std::string new_path = std::string(BREAKWAVE_IMAGE_OUTPUT_DIR) + "/" + name + ".new.png";
  const std::string diff_path = std::string(BREAKWAVE_IMAGE_OUTPUT_DIR) + "/" + name + ".diff.png";
  const char* update = std::getenv("BREAKWAVE_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    Status s = write_png(image, golden_path);
    return s.ok() ? "" : s.message();
  }
  Result<Image> golden = read_png(golden_path);
  if (!golden) {
    (void)write_png(image, new_path);
    return golden.status().message() + "; new image written to " + new_path +
           " (BREAKWAVE_UPDATE_GOLDEN=1 makes it the golden)";
  }
  Result<ImageComparison> cmp = compare_images(image, golden.value(), threshold);
  if (!cmp) return cmp.status().message();
  if (cmp->fraction_over <= allowed_fraction) return "";
  (void)write_png(image, new_path);
  (void)write_png(cmp->diff, diff_path);
  std::ostringstream msg;
  msg << name << ": " << cmp->fraction_over * 100 << "% of pixels differ by more than " << threshold
      << " (allowed " << allowed_fraction * 100 << "%), largest difference " << cmp->max_difference
      << "; see " << new_path << " and " << diff_path;
  return msg.str();
}

}  // namespace breakwave::engine::test
