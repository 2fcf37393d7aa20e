// Pass 3: the wave's water surface.
#include "water_pass.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "shader_program.hpp"

namespace breakwave::engine::detail {
namespace {

// The swash film (x the wave height): transparent up to kSwashStart above the ground, then
// a wet veil, then opaque at kSwashStart + kSwashFade. The beach's outlines end 0.15-0.55
// wave heights above the ground (the tops of the last particles).
constexpr float kSwashStart = 0.3f;
constexpr float kSwashFade = 0.3f;
// foam.glsl's foam_cover: at or below this vertex foam there is no pattern.
constexpr float kFoamShown = 0.12f;

}  // namespace

WaterPass::~WaterPass() {
  for (const auto& by_kind : programs_)
    for (const Program& p : by_kind)
      if (p.id) glDeleteProgram(p.id);
  if (line_program_) glDeleteProgram(line_program_);
}

Status WaterPass::create(const RendererSettings& s) {
  // The six variants of water.frag.glsl: refracting or lean, each with the foam and swash
  // terms (full), the swash term only, or neither (plain).
  constexpr std::array<const char*, kKinds> kind_file{"water_plain.glsl", "water_swash.glsl",
                                                      "none.glsl"};
  for (int kind = 0; kind < kKinds; ++kind)
    for (bool lean : {false, true}) {
      const char* kind_defines = kind_file[static_cast<size_t>(kind)];
      Result<GLuint> built =
          build_program({"version330.glsl", kind_defines, "water.vert.glsl"},
                        {"version330.glsl", lean ? "water_lean.glsl" : "none.glsl", kind_defines,
                         "sky_common.glsl", "foam.glsl", "water.frag.glsl"});
      if (!built) return built.status();
      program(static_cast<Kind>(kind), lean).id = built.value();
    }
  Result<GLuint> line =
      build_program({"version330.glsl", "water_plain.glsl", "water.vert.glsl"}, {"line.frag.glsl"});
  if (!line) return line.status();
  line_program_ = line.value();
  line_view_proj_ = glGetUniformLocation(line_program_, "u_view_proj");
  line_color_ = glGetUniformLocation(line_program_, "u_color");

  refraction_scale_ = s.refraction_scale;
  const glm::vec3 sun = glm::normalize(s.sun_direction);
  for (auto& by_kind : programs_)
    for (Program& p : by_kind) {  // lean ones lack the textures (-1)
      auto loc = [&](const char* name) { return glGetUniformLocation(p.id, name); };
      p.view_proj = loc("u_view_proj");
      p.view = loc("u_view");
      p.eye = loc("u_eye");
      p.inv_viewport = loc("u_inv_viewport");
      p.depth_params = loc("u_depth_params");
      p.crest = loc("u_crest");
      p.foam_scale = loc("u_foam_scale");
      p.ground = loc("u_ground");  // -1 in the plain ones
      p.ground_x = loc("u_ground_x");
      glUseProgram(p.id);  // what is fixed at create
      glUniform3fv(loc("u_sun_dir"), 1, glm::value_ptr(sun));
      glUniform3fv(loc("u_sun_color"), 1, glm::value_ptr(s.sun_color));
      glUniform3fv(loc("u_absorption"), 1, glm::value_ptr(s.water_absorption));
      glUniform3fv(loc("u_scatter_color"), 1, glm::value_ptr(s.water_scatter_color));
      glUniform3fv(loc("u_shallow_color"), 1, glm::value_ptr(s.water_shallow_color));
      glUniform1f(loc("u_refraction_scale"), s.refraction_scale);
      glUniform1f(loc("u_glint_power"), s.glint_power);
      glUniform1i(loc("u_scene_color"), 0);
      glUniform1i(loc("u_scene_depth"), 1);
    }
  glUseProgram(0);

  // The water reads FrameGeometry's SurfaceVertex as is (28 bytes), so uploads are copies.
  mesh_.create();
  bind_surface_vertex_layout();
  glBindVertexArray(0);
  return Status::Ok();
}

void bind_surface_vertex_layout() {
  float_attribute(0, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, px));
  float_attribute(1, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, nx));
  float_attribute(2, 1, sizeof(SurfaceVertex), offsetof(SurfaceVertex, foam));
}

void WaterPass::set_world(const GroundDesc& ground) {
  still_water_y_ = ground.still_water_y;
  wave_height_ = ground.wave_height > 0.0f ? ground.wave_height : 1.0f;
  // The profile in world units, sampled evenly over its x range for water.vert.glsl's
  // ground_height(); without a profile the ground is far below (no swash edge).
  std::array<float, kGroundSamples> height;
  height.fill(-1.0e6f);
  float x0 = 0.0f, per_metre = 0.0f;
  const std::span<const Vec2f> g = ground.profile;
  const float scale = ground.world_scale;
  if (g.size() >= 2 && g.back().x > g.front().x) {
    x0 = g.front().x * scale;
    const float span = (g.back().x - g.front().x) * scale;
    per_metre = static_cast<float>(kGroundSamples - 1) / span;
    size_t seg = 1;
    for (int i = 0; i < kGroundSamples; ++i) {
      const float x = g.front().x + (g.back().x - g.front().x) * static_cast<float>(i) /
                                        static_cast<float>(kGroundSamples - 1);
      while (seg + 1 < g.size() && g[seg].x < x) ++seg;  // the segment [seg - 1, seg] over x
      const Vec2f a = g[seg - 1], b = g[seg];
      const float t = b.x > a.x ? std::clamp((x - a.x) / (b.x - a.x), 0.0f, 1.0f) : 1.0f;
      height[static_cast<size_t>(i)] = (a.y + (b.y - a.y) * t) * scale;
    }
  }
  // The film can be thinner than the fade only where the ground is within reach of the
  // lowest water (a trough, taken as a wave height below still water): from one sample
  // seaward of the first such sample on. Seaward of it upload() need not look the ground up
  // (the film there is over the fade's top, as water.vert.glsl finds it).
  const float reach = still_water_y_ - (1.0f + kSwashStart + kSwashFade) * wave_height_;
  float swash_x = 1.0e30f;  // none: no ground within reach
  for (int i = 0; i < kGroundSamples; ++i)
    if (height[static_cast<size_t>(i)] > reach) {
      swash_x = x0 + (static_cast<float>(i) - 1.0f) / per_metre;
      break;
    }
  swash_x_ = swash_x;
  ground_ = height;
  ground_x0_ = x0, ground_per_metre_ = per_metre;
  swash_top_ = (kSwashStart + kSwashFade) * wave_height_;
  for (const Program* p : {&program(Kind::swash, false), &program(Kind::swash, true),
                           &program(Kind::full, false), &program(Kind::full, true)}) {
    glUseProgram(p->id);
    glUniform1fv(p->ground, kGroundSamples, height.data());
    glUniform4f(p->ground_x, x0, per_metre, kSwashStart * wave_height_,
                1.0f / (kSwashFade * wave_height_));
  }
  glUseProgram(0);
}

float WaterPass::ground_height(float x) const {  // water.vert.glsl's ground_height
  const float t = std::clamp((x - ground_x0_) * ground_per_metre_, 0.0f,
                             static_cast<float>(kGroundSamples - 1));
  const int i = std::min(static_cast<int>(t), kGroundSamples - 2);
  const auto at = [&](int k) { return ground_[static_cast<size_t>(k)]; };
  return at(i) + (at(i + 1) - at(i)) * (t - static_cast<float>(i));
}

void WaterPass::upload(const FrameGeometry& geometry, const glm::vec3* eye) {
  const std::vector<uint32_t>& idx = geometry.indices;
  const std::vector<SurfaceVertex>& vtx = geometry.vertices;
  bool reverse = false;
  if (eye && idx.size() >= 6) {
    auto distance2 = [&](uint32_t i) {
      if (i >= vtx.size()) return 0.0f;  // a bad index: keep the order, draw as given
      const glm::vec3 d = glm::vec3(vtx[i].px, vtx[i].py, vtx[i].pz) - *eye;
      return glm::dot(d, d);
    };
    reverse = distance2(idx.back()) < distance2(idx.front());
  }
  // The triangles by what they need (draw() shades each range with its own program), each
  // in draw order: foam where any vertex is over the foam threshold (the interpolated foam
  // lies between the vertices'), else the swash term where any vertex's film over the
  // ground is under the fade's top (water.vert.glsl interpolates the film between the
  // vertices'; the margin is for rounding), else neither.
  const float film_margin = 1e-3f * wave_height_;
  vertex_kind_.resize(vtx.size());  // grows once, reused
  lo_ = glm::vec3(1e30f), hi_ = glm::vec3(-1e30f);
  for (size_t i = 0; i < vtx.size(); ++i) {
    const SurfaceVertex& v = vtx[i];
    lo_ = glm::min(lo_, glm::vec3(v.px, v.py, v.pz));
    hi_ = glm::max(hi_, glm::vec3(v.px, v.py, v.pz));
    vertex_kind_[i] = v.foam > kFoamShown ? Kind::full
                      : v.px > swash_x_ && v.py - ground_height(v.px) < swash_top_ + film_margin
                          ? Kind::swash
                          : Kind::plain;
  }
  const auto kind_of = [&](uint32_t i) {  // a bad index: drawn as given, fully shaded
    return i < vtx.size() ? vertex_kind_[i] : Kind::full;
  };
  // A counting sort into one index list: each triangle's kind, the kinds' ranges back to back
  // (plain first), then the triangles scattered into their ranges, each in draw order.
  const size_t triangles = idx.size() / 3;
  triangle_kind_.resize(triangles);  // grows once, reused
  std::array<uint32_t, kKinds> count{};
  for (size_t k = 0; k < triangles; ++k) {
    const size_t t = reverse ? triangles - 1 - k : k;  // whole triangles: the winding is kept
    const Kind kind =
        std::max({kind_of(idx[3 * t]), kind_of(idx[3 * t + 1]), kind_of(idx[3 * t + 2])});
    triangle_kind_[k] = kind;
    ++count[static_cast<size_t>(kind)];
  }
  std::array<uint32_t, kKinds> at{};  // each kind's next triangle
  for (size_t kind = 0, end = 0; kind < kKinds; ++kind) {
    at[kind] = static_cast<uint32_t>(end);
    end += count[kind];
    part_end_[kind] = static_cast<uint32_t>(3 * end);
  }
  ordered_.resize(3 * triangles);
  for (size_t k = 0; k < triangles; ++k) {
    const size_t t = reverse ? triangles - 1 - k : k;
    uint32_t* to = ordered_.data() + 3 * size_t(at[static_cast<size_t>(triangle_kind_[k])]++);
    to[0] = idx[3 * t], to[1] = idx[3 * t + 1], to[2] = idx[3 * t + 2];
  }
  mesh_.upload(vtx.data(), vtx.size() * sizeof(SurfaceVertex), ordered_.data(),
               static_cast<uint32_t>(ordered_.size()));
}

std::optional<ScreenRect> WaterPass::reads(const FrameContext& frame) const {
  if (mesh_.index_count() == 0) return ScreenRect{};
  const std::optional<ScreenRect> own = screen_rect(frame, lo_, hi_, 0.0f);
  if (!own) return std::nullopt;
  const float bend =
      refraction_scale_ / own->nearest * static_cast<float>(std::max(frame.width, frame.height));
  return screen_rect(frame, lo_, hi_, bend + 1.0f);
}

void WaterPass::use(const FrameContext& frame, const RenderToggles& toggles,
                    const WaterInputs& inputs, Kind kind) const {
  const Program& p = program(kind, !toggles.refraction);
  glUseProgram(p.id);
  glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniformMatrix4fv(p.view, 1, GL_FALSE, glm::value_ptr(frame.view));
  glUniform3fv(p.eye, 1, glm::value_ptr(frame.eye));
  glUniform2f(p.inv_viewport, 1.0f / static_cast<float>(frame.width),
              1.0f / static_cast<float>(frame.height));
  glUniform2f(p.depth_params, frame.near_plane, frame.far_plane);
  glUniform2f(p.crest, still_water_y_, 1.0f / wave_height_);
  glUniform1f(p.foam_scale, 12.0f / wave_height_);  // foam cells a 12th of the wave height
  if (toggles.refraction) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, inputs.behind_color);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, inputs.behind_depth);
    glActiveTexture(GL_TEXTURE0);
  }
}

void WaterPass::draw_lines(const FrameContext& frame, float r, float g, float b) const {
  glUseProgram(line_program_);
  glUniformMatrix4fv(line_view_proj_, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniform4f(line_color_, r, g, b, 1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  mesh_.draw();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void WaterPass::draw(const FrameContext& frame, const RenderToggles& toggles,
                     const WaterInputs& inputs) const {
  if (mesh_.index_count() == 0) return;
  if (toggles.wireframe) {
    draw_lines(frame, 0.1f, 0.35f, 0.5f);
    return;
  }
  uint32_t first = 0;
  for (int k = 0; k < kKinds; ++k) {
    const auto kind = static_cast<Kind>(k);
    const uint32_t end = part_end_[static_cast<size_t>(k)];
    if (end == first) continue;
    use(frame, toggles, inputs, kind);
    // The lean path's swash edge fades out by blending (the colour buffer's alpha is kept);
    // the refracting one mixes in its copy of the scene.
    if (kind != Kind::plain && !toggles.refraction) {
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    }
    mesh_.draw_range(first, end - first);
    glDisable(GL_BLEND);
    first = end;
  }
  if (toggles.outlines) {
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);  // lines win the depth test against their own faces
    draw_lines(frame, 0.05f, 0.1f, 0.15f);
    glDisable(GL_POLYGON_OFFSET_LINE);
  }
}

}  // namespace breakwave::engine::detail
