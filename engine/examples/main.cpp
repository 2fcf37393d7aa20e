// The smallest SDL2 game loop that plays breaking waves with breakwave: two waves with different
// seeds placed one after the other along a curved bay, and a buoy that floats on them by the
// runtime's water queries (water_height, surface_normal).
//   breakwave-embedding-example WAVE.bwave [FRAMES]
// Runs until the window is closed, or for FRAMES frames when given.
#include <SDL.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/engine/allocator_tuning.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/wave_instance.hpp"

namespace {

// Points of a circular arc (the bay), from angle a0 to a1 [rad] about `centre`, in the world's
// (x, z) plane. The wave travels along the curve's normal: for an arc walked anticlockwise seen
// from above (+y), towards its centre, where the lines converge like a bay's swell.
std::vector<std::array<float, 2>> arc(std::array<float, 2> centre, float radius, float a0,
                                      float a1) {
  std::vector<std::array<float, 2>> points;
  for (int i = 0; i <= 16; ++i) {
    const float a = a0 + (a1 - a0) * float(i) / 16;
    points.push_back({centre[0] + radius * std::cos(a), centre[1] - radius * std::sin(a)});
  }
  return points;
}

// Appends `part` to `all` (indices moved past the vertices already there).
void append(const breakwave::FrameGeometry& part, breakwave::FrameGeometry& all) {
  const uint32_t base = uint32_t(all.vertices.size());
  all.vertices.insert(all.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (uint32_t i : part.indices) all.indices.push_back(base + i);
  all.sprites.insert(all.sprites.end(), part.sprites.begin(), part.sprites.end());
}

// A buoy: held at (x, z), its height follows the water with a damped spring; it tilts with the
// surface normal.
struct Buoy {
  float x = 0, z = 0, y = 0, vy = 0;
  std::array<float, 3> up{0, 1, 0};
  void step(const std::vector<breakwave::WaveInstancePtr>& waves, float still_water, float dt) {
    // The highest water of the waves that cover the point (a trough too: the buoy sinks into
    // it); still water where none does.
    bool covered = false;
    float water = still_water;
    up = {0, 1, 0};
    for (const auto& w : waves) {
      bool on = false;
      const auto h = w->water_height(x, z, &on);
      if (!h.ok() || !on || (covered && h.value() <= water)) continue;
      const auto n = w->surface_normal(x, z);
      if (!n.ok()) continue;
      covered = true;
      water = h.value(), up = n.value();
    }
    vy += (40.0f * (water - y) - 6.0f * vy) * dt;  // buoyancy and drag, per unit mass
    y += vy * dt;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s WAVE.bwave [FRAMES]\n", argv[0]);
    return 2;
  }
  breakwave::engine::keep_freed_memory_for_reuse();  // cheaper frames under software GL
  const long max_frames = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 0;

  // 1. Load the asset once; any number of instances share it.
  auto asset = breakwave::Asset::load_file(argv[1]);
  if (!asset) return std::fprintf(stderr, "%s\n", asset.status().message().c_str()), 1;

  // 2. Two waves at game scale (Froude: lengths x 10, times x sqrt(10)), different seeds, one
  //    after the other along a bay of radius 80 m; their open edges taper to still water.
  std::vector<breakwave::WaveInstancePtr> waves;
  for (int i = 0; i < 2; ++i) {
    breakwave::WaveSettings settings = breakwave::default_wave_settings();
    settings.world_scale = 10.0f;
    settings.seed = 1 + uint64_t(i);
    auto wave = breakwave::WaveInstance::create(asset.value(), settings);
    if (!wave) return std::fprintf(stderr, "%s\n", wave.status().message().c_str()), 1;
    breakwave::WavePlacement place;
    place.coast =
        arc({0.0f, 0.0f}, 80.0f, -0.7f + 0.72f * float(i), -0.7f + 0.72f * float(i) + 0.7f);
    place.taper = {6.0f, 8.0f};  // [m] crest ends, offshore
    if (auto s = wave.value()->set_placement(place); !s.ok())
      return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
    waves.push_back(std::move(wave).value());
  }
  const float still_water = waves[0]->still_water_level();

  // 3. A window with a GL 3.3 core context, and the renderer.
  auto window = breakwave::engine::Window::create({});
  if (!window) return std::fprintf(stderr, "%s\n", window.status().message().c_str()), 1;
  breakwave::engine::RendererSettings settings;
  settings.width = window.value()->drawable_width();
  settings.height = window.value()->drawable_height();
  auto renderer = breakwave::engine::Renderer::create(settings);
  if (!renderer) return std::fprintf(stderr, "%s\n", renderer.status().message().c_str()), 1;

  // 4. The camera frames both waves' boxes over the whole loop (no build needed).
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& w : waves) {
    const breakwave::WorldBox b = w->loop_bounds();
    lo = glm::min(lo, glm::vec3(b.lo[0], b.lo[1], b.lo[2]));
    hi = glm::max(hi, glm::vec3(b.hi[0], b.hi[1], b.hi[2]));
  }
  const breakwave::engine::OrbitCamera camera = breakwave::engine::frame_bounds(lo, hi);
  // The buoy: on the first wave, a quarter of the way in from its paddle side, mid-crest.
  Buoy buoy;
  {
    const breakwave::WorldBox b = waves[0]->loop_bounds();
    buoy.x = 0.5f * (b.lo[0] + b.hi[0]), buoy.z = 0.5f * (b.lo[2] + b.hi[2]), buoy.y = still_water;
  }

  // 5. The game loop: advance by real time, build what the camera sees, float the buoy, draw.
  std::vector<breakwave::FrameGeometry> parts(waves.size());  // reused every frame
  breakwave::FrameGeometry scene;
  auto previous = std::chrono::steady_clock::now();
  for (long frame = 0; max_frames == 0 || frame < max_frames; ++frame) {
    SDL_Event e;
    bool quit = false;
    while (SDL_PollEvent(&e)) quit = quit || e.type == SDL_QUIT;
    if (quit) break;
    const auto now = std::chrono::steady_clock::now();
    const double dt = max_frames ? 1.0 / 60 : std::chrono::duration<double>(now - previous).count();
    previous = now;
    const int w = window.value()->drawable_width(), h = window.value()->drawable_height();
    if (w != renderer.value()->settings().width || h != renderer.value()->settings().height)
      (void)renderer.value()->resize(w, h);
    const auto view =
        breakwave::engine::make_view(camera, static_cast<float>(w) / static_cast<float>(h));
    scene.vertices.clear(), scene.indices.clear(), scene.sprites.clear();
    for (size_t i = 0; i < waves.size(); ++i) {
      if (auto s = waves[i]->advance(dt); !s.ok())
        return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
      if (auto s = waves[i]->build(view, parts[i]); !s.ok())
        return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
      append(parts[i], scene);
    }
    buoy.step(waves, still_water, float(dt));
    // The buoy as two sprites: its body on the water and the top of its mast along the normal.
    for (const float up : {0.0f, 1.5f}) {
      breakwave::SpraySprite s{};
      s.x = buoy.x + up * buoy.up[0], s.y = buoy.y + 0.4f + up * buoy.up[1],
      s.z = buoy.z + up * buoy.up[2];
      s.size = up > 0 ? 0.4f : 1.0f;
      s.r = 1.0f, s.g = 0.35f, s.b = 0.05f, s.a = 1.0f;
      scene.sprites.push_back(s);
    }
    if (max_frames && frame % 60 == 0)
      std::printf("t = %5.2f s: buoy at y = %.3f m (still water %.3f m), tilt %.1f deg\n",
                  waves[0]->time_seconds(), buoy.y, still_water,
                  std::acos(std::min(1.0f, buoy.up[1])) * 57.29578f);
    renderer.value()->upload(scene, camera.eye());  // nearest-first: less overdraw
    renderer.value()->draw(camera);
    renderer.value()->present(w, h);
    window.value()->swap();
  }
  return 0;
}
