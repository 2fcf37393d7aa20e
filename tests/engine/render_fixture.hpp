// Shared set-up for the image tests: a headless context, a renderer at a small fixed size,
// the synthetic beach at a fixed time, and a fixed camera.
#pragma once

#include <memory>
#include <string>

#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/engine/synthetic_wave.hpp"

namespace breakwave::engine::test {

inline constexpr int kWidth = 320;
inline constexpr int kHeight = 180;

struct RenderFixture {
  std::unique_ptr<HeadlessContext> context;
  std::unique_ptr<Renderer> renderer;
  SyntheticWave wave;
  FrameGeometry geometry;
  OrbitCamera camera;
  std::string error;  // set when set-up failed

  explicit RenderFixture(const RendererSettings& settings);
  // Renders the synthetic wave at time t into `out`.
  Status render(double t, Image& out);
  // Pixel (column, row from the top) where a world point lands; false if off screen.
  bool project(const glm::vec3& world, int& column, int& row) const;
};

RendererSettings test_settings();

// Pixel (column, row from the top) of a `width` x `height` picture from `camera` where a world
// point lands; false if off screen.
bool project(const OrbitCamera& camera, int width, int height, const glm::vec3& world, int& column,
             int& row);

// Compares `image` with golden/<name>.png (threshold per channel, allowed fraction beyond).
// Writes <name>.new.png and <name>.diff.png into the build folder when they differ, and
// rewrites the golden instead when BREAKWAVE_UPDATE_GOLDEN=1. Returns "" when it passes.
std::string check_golden(const Image& image, const std::string& name, int threshold,
                         double allowed_fraction);

}  // namespace breakwave::engine::test
