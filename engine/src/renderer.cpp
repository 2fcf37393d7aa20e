// Renderer: runs the passes (one file each, *_pass.cpp) for a FrameGeometry. See renderer.hpp.
#include "breakwave/engine/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <string>

#include "gl_api.hpp"
#include "ground_pass.hpp"
#include "ocean_pass.hpp"
#include "pass_timer.hpp"
#include "render_target.hpp"
#include "sky_pass.hpp"
#include "spray_pass.hpp"
#include "water_pass.hpp"

namespace breakwave::engine {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

struct Renderer::Impl {
  detail::GroundPass ground;
  detail::WaterPass water;
  detail::OceanPass ocean;
  detail::SkyPass sky;
  detail::SprayPass spray;
  detail::RenderTarget scene;   // ground + sky, then the water and spray on top
  detail::RenderTarget behind;  // copy of the scene before the water, read by refraction
  detail::PassTimer<kRenderPassNames.size()> timer;
  bool timing = false;  // this frame's passes are timed

  std::array<double, kRenderPassNames.size()> pass_wall_ms{}, pass_cpu_ms{};

  // Runs `pass`; when timing, between timer queries and between two glFinish calls, so its
  // wall and CPU time are its own (a software rasterizer such as llvmpipe runs a pass's
  // work when it is flushed, which its timer queries do not follow).
  template <typename F>
  void run(RenderPass pass, F&& f) {
    if (!timing) {
      f();
      return;
    }
    glFinish();
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    timer.begin(static_cast<size_t>(pass));
    f();
    timer.end();
    glFinish();
    pass_wall_ms[static_cast<size_t>(pass)] = ms_since(start);
    pass_cpu_ms[static_cast<size_t>(pass)] =
        1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererSettings& settings) {
  std::unique_ptr<Renderer> r(new Renderer());
  r->settings_ = settings;
  Impl& m = *r->impl_;
  if (Status s = m.ground.create(settings); !s.ok()) return s;
  if (Status s = m.water.create(settings); !s.ok()) return s;
  if (Status s = m.ocean.create(settings); !s.ok()) return s;
  if (Status s = m.sky.create(settings); !s.ok()) return s;
  if (Status s = m.spray.create(settings); !s.ok()) return s;
  if (Status s = r->resize(settings.width, settings.height); !s.ok()) return s;
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status(StatusCode::internal,
                  "GL error 0x" + std::to_string(e) + " while creating the renderer");
  return r;
}

Status Renderer::set_ground(const GroundDesc& ground) {
  if (!(ground.z_max > ground.z_min) || !(ground.world_scale > 0.0f))
    return Status(StatusCode::invalid_argument, "ground: need z_max > z_min and world_scale > 0");
  if (ground.surroundings && (!(ground.reach > 0.0f) || !(ground.wave_height > 0.0f)))
    return Status(StatusCode::invalid_argument,
                  "ground: surroundings need reach > 0 and wave_height > 0");
  impl_->ground.set_ground(ground);
  impl_->ocean.set_ground(ground);
  impl_->water.set_world(ground);
  return Status::Ok();
}

Status Renderer::resize(int width, int height) {
  if (Status s = impl_->scene.resize(width, height); !s.ok()) return s;
  if (Status s = impl_->behind.resize(width, height); !s.ok()) return s;
  settings_.width = width;
  settings_.height = height;
  return Status::Ok();
}

void Renderer::upload(const FrameGeometry& geometry) { upload_surface(geometry, nullptr); }

void Renderer::upload(const FrameGeometry& geometry, const glm::vec3& eye) {
  upload_surface(geometry, &eye);
}

void Renderer::upload_surface(const FrameGeometry& geometry, const glm::vec3* eye) {
  const auto start = Clock::now();
  impl_->water.upload(geometry, eye);
  if (toggles_.spray) impl_->spray.upload(geometry);
  timings_.upload_ms = ms_since(start);
  timings_.triangles = impl_->water.triangles();
  timings_.sprites = toggles_.spray ? impl_->spray.sprites() : 0;
}

void Renderer::draw(const OrbitCamera& camera) {
  const auto start = Clock::now();
  Impl& m = *impl_;
  const RenderToggles& t = toggles_;
  detail::FrameContext frame;
  frame.width = m.scene.width();
  frame.height = m.scene.height();
  frame.view = camera.view();
  frame.proj =
      camera.projection(static_cast<float>(frame.width) / static_cast<float>(frame.height));
  frame.view_proj = frame.proj * frame.view;
  frame.eye = camera.eye();
  frame.sun = glm::normalize(settings_.sun_direction);
  frame.near_plane = camera.near_plane;
  frame.far_plane = camera.far_plane;
  m.timing = t.pass_times;
  m.timer.start_frame();
  m.pass_wall_ms.fill(0.0);
  m.pass_cpu_ms.fill(0.0);

  glBindFramebuffer(GL_FRAMEBUFFER, m.scene.framebuffer());
  glViewport(0, 0, frame.width, frame.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // ground and water are open sheets seen from both sides
  // The clear is the sky's flat lower part; the sky pass shades only the rows above it.
  glClearColor(detail::kSkyBelow.x, detail::kSkyBelow.y, detail::kSkyBelow.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  m.run(RenderPass::ground, [&] { m.ground.draw(frame); });
  // Keep what lies behind the water for refraction and thickness. The sky is not in it
  // yet: behind water that has only sky beyond it the thickness is the far plane's, so
  // nothing of that colour is transmitted (exp(-absorption * thickness) ~ 0).
  // Only the part the water reads is copied.
  if (t.refraction && !t.wireframe) {
    const detail::ScreenRect r =
        m.water.reads(frame).value_or(detail::ScreenRect{0, 0, frame.width, frame.height});
    if (!r.empty())
      m.run(RenderPass::scene_copy, [&] {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m.scene.framebuffer());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.behind.framebuffer());
        glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1,
                          GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, m.scene.framebuffer());
      });
  }
  const detail::WaterInputs inputs{m.behind.color(), m.behind.depth()};
  m.run(RenderPass::water, [&] { m.water.draw(frame, t, inputs); });
  // The ocean, and after it the bed it covers (ground_pass.hpp): of that only what shows
  // through the wave's footprint is shaded. Timed as the ocean's.
  if (!m.ocean.empty())
    m.run(RenderPass::ocean, [&] {
      m.ocean.draw(frame, t);
      m.ground.draw_under_sheet(frame);
    });
  // The sky after ground and water, so no sky pixel is shaded only to be covered.
  m.run(RenderPass::sky, [&] { m.sky.draw(frame); });
  if (t.spray) m.run(RenderPass::spray, [&] { m.spray.draw(frame); });
  glBindVertexArray(0);
  glUseProgram(0);
  timings_.draw_ms = ms_since(start);
}

void Renderer::finish() {
  const auto start = Clock::now();
  glFinish();
  timings_.finish_ms = ms_since(start);
  timings_.pass_gpu_ms.fill(0.0);
  if (impl_->timing) impl_->timer.collect(timings_.pass_gpu_ms);
  timings_.pass_wall_ms = impl_->pass_wall_ms;
  timings_.pass_cpu_ms = impl_->pass_cpu_ms;
}

Status Renderer::read_pixels(Image& out) {
  const int w = impl_->scene.width(), h = impl_->scene.height();
  out.width = w;
  out.height = h;
  out.rgba.resize(static_cast<size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->scene.framebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  // GL's first row is the bottom one; PNG's is the top.
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(out.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     out.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     out.rgba.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status(StatusCode::internal,
                  "GL error 0x" + std::to_string(e) + " while reading pixels");
  return Status::Ok();
}

void Renderer::present(int window_width, int window_height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->scene.framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, impl_->scene.width(), impl_->scene.height(), 0, 0, window_width,
                    window_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace breakwave::engine
