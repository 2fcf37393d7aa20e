// breakwave-play: an interactive viewer for a wave asset in an SDL2 window.
//
// Mouse: left-drag orbits, right-drag or wheel zooms, middle-drag pans.
// Keys: W/A/S/D/Q/E fly the target, Space pauses, N steps one frame while paused,
// +/- doubles/halves the lines, L cycles outline decimation (off, 2, 5 mm), T toggles
// distant-line thinning, R toggles refraction (lean water), P spray, F wireframe,
// O outlines, C writes a screenshot PNG, Esc quits. Frame stats are in the title bar.
#include <SDL.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "breakwave/engine/allocator_tuning.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "tool_options.hpp"
#include "tool_session.hpp"

namespace {

using namespace breakwave;
using Clock = std::chrono::steady_clock;

struct PlayState {
  bool running = true;
  bool paused = false;
  bool step = false;
  bool screenshot = false;
  int screenshot_count = 0;
};

// Applies one input event to the camera, the renderer's toggles and the play state.
// (The window size is polled each frame, so resizes need no event here.)
void handle_event(const SDL_Event& e, engine::OrbitCamera& camera, engine::RenderToggles& rs,
                  PlayState& st, tools::Session& world, bool& lines_changed) {
  tools::WaveSource& wave = *world.wave;
  switch (e.type) {
    case SDL_QUIT:
      st.running = false;
      break;
    case SDL_MOUSEMOTION:
      if (e.motion.state & SDL_BUTTON_LMASK) {
        camera.yaw -= 0.005f * static_cast<float>(e.motion.xrel);
        camera.pitch =
            std::clamp(camera.pitch + 0.005f * static_cast<float>(e.motion.yrel), -1.4f, 1.4f);
      } else if (e.motion.state & SDL_BUTTON_RMASK) {
        camera.distance =
            std::max(0.1f, camera.distance * (1.0f + 0.01f * static_cast<float>(e.motion.yrel)));
      } else if (e.motion.state & SDL_BUTTON_MMASK) {
        const glm::mat4 v = camera.view();
        const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
        const float k = 0.0015f * camera.distance;
        camera.target += k * (-static_cast<float>(e.motion.xrel) * right +
                              static_cast<float>(e.motion.yrel) * up);
      }
      break;
    case SDL_MOUSEWHEEL:
      camera.distance = std::max(0.1f, camera.distance * (e.wheel.y > 0 ? 0.9f : 1.1f));
      break;
    case SDL_KEYDOWN: {
      const glm::mat4 v = camera.view();
      const glm::vec3 forward(-v[0][2], 0.0f, -v[2][2]), right(v[0][0], 0.0f, v[2][0]);
      const float k = 0.05f * camera.distance;
      switch (e.key.keysym.sym) {
        case SDLK_ESCAPE:
          st.running = false;
          break;
        case SDLK_SPACE:
          st.paused = !st.paused;
          break;
        case SDLK_n:
          st.step = true;
          break;
        case SDLK_w:
          camera.target += k * forward;
          break;
        case SDLK_s:
          camera.target -= k * forward;
          break;
        case SDLK_a:
          camera.target -= k * right;
          break;
        case SDLK_d:
          camera.target += k * right;
          break;
        case SDLK_q:
          camera.target.y -= k;
          break;
        case SDLK_e:
          camera.target.y += k;
          break;
        case SDLK_PLUS:
        case SDLK_EQUALS:
        case SDLK_KP_PLUS:
          if (wave.set_lines(std::min(wave.lines() * 2, 4096u)).ok()) lines_changed = true;
          break;
        case SDLK_MINUS:
        case SDLK_KP_MINUS:
          if (wave.set_lines(std::max(wave.lines() / 2, 2u)).ok()) lines_changed = true;
          break;
        case SDLK_l: {  // LOD: outline decimation tolerance off -> 2 mm -> 5 mm -> off
          const float next = wave.decimation_tolerance() <= 0.0f    ? 0.002f
                             : wave.decimation_tolerance() < 0.004f ? 0.005f
                                                                    : 0.0f;
          (void)tools::set_lod(world, next, wave.thinning_distance());
          break;
        }
        case SDLK_t:  // LOD: thinning off, or on as the default picks it for the current camera
          (void)tools::set_lod(world, wave.decimation_tolerance(),
                               wave.thinning_distance() > 0.0f
                                   ? 0.0f
                                   : tools::kAutoThinningPerDistance * camera.distance);
          break;
        case SDLK_r:
          rs.refraction = !rs.refraction;
          break;
        case SDLK_p:
          rs.spray = !rs.spray;
          break;
        case SDLK_f:
          rs.wireframe = !rs.wireframe;
          break;
        case SDLK_o:
          rs.outlines = !rs.outlines;
          break;
        case SDLK_c:
          st.screenshot = true;
          break;
        default:
          break;
      }
      break;
    }
    default:
      break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Interactive viewer: orbit with the mouse, Space pauses, N steps, +/- lines, L decimation, "
      "T thinning, R/P/F/O toggle refraction, spray, wireframe, outlines, C screenshot, Esc quits.",
      "breakwave-play"};
  app.set_version_flag("--version", BREAKWAVE_VERSION);
  tools::SourceOptions source_options;
  tools::ViewOptions view_options;
  view_options.camera = "crest";  // open on the curl, at the moment it overturns most
  view_options.time = "overturn";
  std::string size_text = "1280x720", screenshot_path;
  int max_frames = 0;
  bool no_vsync = false;
  app.add_option("--size", size_text, "initial window size WxH");
  app.add_option("--frames", max_frames, "quit after this many frames (0: run until closed)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--screenshot", screenshot_path, "write the last frame to this PNG on exit");
  app.add_flag("--no-vsync", no_vsync, "do not wait for the display's refresh");
  tools::add_source_options(app, source_options, 4096);
  tools::add_view_options(app, view_options);
  CLI11_PARSE(app, argc, argv);
  // The coast has only the overview (the hero views stand in the flume's frame).
  if (source_options.scene == "coast" && app.count("--camera") == 0)
    view_options.camera = "overview";
  engine::keep_freed_memory_for_reuse();  // llvmpipe allocates per draw; see the header

  int width = 0, height = 0;
  if (!tools::parse_size(size_text, width, height)) {
    std::fprintf(stderr, "breakwave-play: --size '%s' is not WxH with positive W and H\n",
                 size_text.c_str());
    return 2;
  }
  if (!tools::check_source_options("breakwave-play", source_options)) return 2;
  Result<std::unique_ptr<tools::Session>> session =
      tools::open_session(source_options, view_options);
  if (!session) {
    std::fprintf(stderr, "breakwave-play: %s\n", session.status().message().c_str());
    return 1;
  }
  tools::Session& world = *session.value();
  tools::WaveSource& wave = *world.wave;
  const FrameGeometry& geometry = world.geometry;
  engine::OrbitCamera camera = world.camera;

  engine::WindowSettings ws;
  ws.title = "breakwave-play";
  ws.width = width;
  ws.height = height;
  ws.vsync = !no_vsync;
  Result<std::unique_ptr<engine::Window>> window = engine::Window::create(ws);
  if (!window) {
    std::fprintf(stderr, "breakwave-play: %s\n", window.status().message().c_str());
    return 1;
  }
  engine::RendererSettings rs;
  rs.width = window.value()->drawable_width();
  rs.height = window.value()->drawable_height();
  Result<std::unique_ptr<engine::Renderer>> created = engine::Renderer::create(rs);
  if (!created) {
    std::fprintf(stderr, "breakwave-play: renderer: %s\n", created.status().message().c_str());
    return 1;
  }
  engine::Renderer& renderer = *created.value();
  if (Status st = tools::place_world(renderer, world); !st.ok()) {
    std::fprintf(stderr, "breakwave-play: ground: %s\n", st.message().c_str());
    return 1;
  }
  std::printf("breakwave-play: %s%s, %s, world scale %g\n", wave.description().c_str(),
              world.coast ? ", coast scene (two waves and a buoy)" : "",
              engine::gl_description().c_str(), wave.world_scale());

  PlayState st;
  int frame = 0;
  auto last_title = Clock::now();
  int frames_since_title = 0;
  double frame_ms_sum = 0;
  while (st.running) {
    const auto start = Clock::now();
    SDL_Event e;
    bool lines_changed = false;
    while (SDL_PollEvent(&e)) handle_event(e, camera, renderer.toggles(), st, world, lines_changed);
    if (lines_changed && tools::reframe(world).ok() &&
        !world.empty)  // a new instance spans another z range
      (void)tools::place_world(renderer, world);
    const int dw = window.value()->drawable_width(), dh = window.value()->drawable_height();
    if (dw != renderer.settings().width || dh != renderer.settings().height)
      (void)renderer.resize(dw, dh);
    if (!st.paused || st.step) {
      if (Status s = tools::advance(world, 1.0 / 60.0); !s.ok()) {
        std::fprintf(stderr, "breakwave-play: advance: %s\n", s.message().c_str());
        return 1;
      }
      st.step = false;
    }
    const float aspect = static_cast<float>(dw) / static_cast<float>(std::max(dh, 1));
    if (Status s = tools::build(world, engine::make_view(camera, aspect, true)); !s.ok()) {
      std::fprintf(stderr, "breakwave-play: build: %s\n", s.message().c_str());
      return 1;
    }
    renderer.upload(geometry, camera.eye());
    renderer.draw(camera);
    const bool last = max_frames > 0 && frame + 1 >= max_frames;
    if (st.screenshot || (last && !screenshot_path.empty())) {
      engine::Image image;
      const std::string path =
          last && !screenshot_path.empty()
              ? screenshot_path
              : "breakwave-screenshot-" + std::to_string(st.screenshot_count++) + ".png";
      Status s = renderer.read_pixels(image);
      if (s.ok()) s = engine::write_png(image, path);
      std::printf("breakwave-play: screenshot %s: %s\n", path.c_str(),
                  s.ok() ? "written" : s.message().c_str());
      if (!s.ok() && last) return 1;
      st.screenshot = false;
    }
    renderer.present(dw, dh);
    window.value()->swap();
    ++frame;
    frame_ms_sum += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    ++frames_since_title;
    if (Clock::now() - last_title > std::chrono::milliseconds(500)) {
      char title[256];
      std::snprintf(title, sizeof title,
                    "breakwave-play | %.1f fps (%.1f ms) | %u lines | %zu tris | %zu sprites | lod "
                    "%.3g m, %.3g m%s",
                    1000.0 * frames_since_title / frame_ms_sum, frame_ms_sum / frames_since_title,
                    wave.lines(), geometry.indices.size() / 3, geometry.sprites.size(),
                    wave.decimation_tolerance(), wave.thinning_distance(),
                    st.paused ? " | paused" : "");
      window.value()->set_title(title);
      last_title = Clock::now();
      frames_since_title = 0;
      frame_ms_sum = 0;
    }
    if (last) st.running = false;
  }
  std::printf("breakwave-play: %d frames\n", frame);
  return 0;
}
