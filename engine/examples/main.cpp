// The smallest SDL2 game loop that plays a breaking wave with breakwave.
//   breakwave-embedding-example WAVE.bwave [FRAMES]
// Runs until the window is closed, or for FRAMES frames when given.
#include <SDL.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "breakwave/asset.hpp"
#include "breakwave/engine/allocator_tuning.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/wave_instance.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s WAVE.bwave [FRAMES]\n", argv[0]);
    return 2;
  }
  breakwave::engine::keep_freed_memory_for_reuse();  // cheaper frames under software GL
  const long max_frames = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 0;

  // 1. Load the asset once; any number of instances may share it.
  auto asset = breakwave::Asset::load_file(argv[1]);
  if (!asset) return std::fprintf(stderr, "%s\n", asset.status().message().c_str()), 1;

  // 2. One wave in the world, with the documented default settings.
  auto wave = breakwave::WaveInstance::create(asset.value(), breakwave::default_wave_settings());
  if (!wave) return std::fprintf(stderr, "%s\n", wave.status().message().c_str()), 1;

  // 3. A window with a GL 3.3 core context, and the renderer.
  auto window = breakwave::engine::Window::create({});
  if (!window) return std::fprintf(stderr, "%s\n", window.status().message().c_str()), 1;
  breakwave::engine::RendererSettings settings;
  settings.width = window.value()->drawable_width();
  settings.height = window.value()->drawable_height();
  auto renderer = breakwave::engine::Renderer::create(settings);
  if (!renderer) return std::fprintf(stderr, "%s\n", renderer.status().message().c_str()), 1;

  // 4. Build every line once to place the camera and the ground under the wave.
  breakwave::FrameGeometry geometry;  // reused every frame: no per-frame allocation
  breakwave::View everything;
  everything.cull = false;
  if (auto s = wave.value()->build(everything, geometry); !s.ok())
    return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
  glm::vec3 lo(0.0f), hi(1.0f);
  breakwave::engine::geometry_bounds(geometry, lo, hi);
  const breakwave::engine::OrbitCamera camera = breakwave::engine::frame_bounds(lo, hi);
  (void)renderer.value()->set_ground({asset.value()->ground_profile(), 1.0f, lo.z, hi.z});

  // 5. The game loop: advance by real time, build what the camera sees, draw, present.
  auto previous = std::chrono::steady_clock::now();
  for (long frame = 0; max_frames == 0 || frame < max_frames; ++frame) {
    SDL_Event e;
    bool quit = false;
    while (SDL_PollEvent(&e)) quit = quit || e.type == SDL_QUIT;
    if (quit) break;
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - previous).count();
    previous = now;
    const int w = window.value()->drawable_width(), h = window.value()->drawable_height();
    if (w != renderer.value()->settings().width || h != renderer.value()->settings().height)
      (void)renderer.value()->resize(w, h);
    if (auto s = wave.value()->advance(dt); !s.ok()) return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
    const auto view = breakwave::engine::make_view(camera, static_cast<float>(w) / static_cast<float>(h));
    if (auto s = wave.value()->build(view, geometry); !s.ok())
      return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
    renderer.value()->upload(geometry, camera.eye());  // nearest-first: less overdraw
    renderer.value()->draw(camera);
    renderer.value()->present(w, h);
    window.value()->swap();
  }
  return 0;
}
