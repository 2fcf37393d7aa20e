// Pass 4: the ocean around the wave.
#include "ocean_pass.hpp"

#include <algorithm>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "ground_mesh.hpp"
#include "ground_pass.hpp"
#include "shader_program.hpp"

namespace breakwave::engine::detail {

void build_ocean_sheet(std::span<const Vec2f> bed, std::span<const float> x_breaks,
                       std::span<const float> z_breaks, float level, float inner_x, float z_min,
                       float z_max, std::vector<OceanVertex>& vertices,
                       std::vector<uint32_t>& indices) {
  vertices.clear();
  indices.clear();
  if (bed.size() < 2 || z_breaks.size() < 2) return;
  const std::vector<Vec2f> split = split_bed(bed, level, inner_x);
  std::vector<float> xs;
  for (float x : x_breaks)
    if (x > bed.front().x && x < bed.back().x) xs.push_back(x);
  for (const Vec2f& p : split) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // The slope of split segment i ([i - 1, i]), +-kWallSlope where it is vertical.
  auto slope_of = [&](size_t i) {
    const Vec2f p = split[i - 1], q = split[i];
    if (q.x > p.x) return std::clamp((q.y - p.y) / (q.x - p.x), -kWallSlope, kWallSlope);
    return q.y >= p.y ? kWallSlope : -kWallSlope;
  };
  size_t seg = 1;
  for (size_t c = 1; c < xs.size(); ++c) {
    const float xa = xs[c - 1], xb = xs[c], mid = 0.5f * (xa + xb);
    while (seg + 1 < split.size() && split[seg].x < mid) ++seg;  // [seg - 1, seg] holds mid
    const Vec2f p = split[seg - 1], q = split[seg];              // p.x < mid <= q.x
    const float slope = slope_of(seg);
    if (!(p.y + slope * (mid - p.x) < level)) continue;  // land: the ground covers the sheet
    const float slope_lo = seg >= 2 ? slope_of(seg - 1) : slope;
    const float slope_hi = seg + 1 < split.size() ? slope_of(seg + 1) : slope;
    const auto base = static_cast<uint32_t>(vertices.size());
    bool used = false;
    for (size_t k = 0; k < z_breaks.size(); ++k) {
      for (float x : {xa, xb})
        vertices.push_back({x, level, z_breaks[k], std::max(level - p.y - slope * (x - p.x), 0.0f),
                            slope, p.x, slope_lo, q.x, slope_hi});
      if (k == 0) continue;
      const float z_mid = 0.5f * (z_breaks[k - 1] + z_breaks[k]);
      if (mid >= inner_x && z_mid > z_min && z_mid < z_max) continue;  // under the wave
      const uint32_t a = base + 2 * static_cast<uint32_t>(k - 1), b = a + 1, cc = a + 2, d = a + 3;
      for (uint32_t v : {a, cc, b, b, cc, d}) indices.push_back(v);
      used = true;
    }
    if (!used) vertices.resize(base);
  }
}

OceanPass::~OceanPass() {
  for (GLuint p : {full_.id, lean_.id})
    if (p) glDeleteProgram(p);
}

Status OceanPass::create(const RendererSettings& s) {
  const glm::vec3 sun = glm::normalize(s.sun_direction);
  for (bool lean : {false, true}) {
    Result<GLuint> built = build_program(
        {"version330.glsl", "sky_common.glsl", "ground_common.glsl", "ocean.vert.glsl"},
        {"version330.glsl", lean ? "water_lean.glsl" : "none.glsl", "sky_common.glsl",
         "ground_common.glsl", "ocean.frag.glsl"});
    if (!built) return built.status();
    Program& p = lean ? lean_ : full_;
    p.id = built.value();
    auto loc = [&](const char* name) { return glGetUniformLocation(p.id, name); };
    p.view_proj = loc("u_view_proj");
    p.eye = loc("u_eye");
    p.forward = loc("u_forward");
    glUseProgram(p.id);  // what is fixed at create (the lean program lacks the bed's: -1)
    glUniform3fv(loc("u_sun_dir"), 1, glm::value_ptr(sun));
    glUniform3fv(loc("u_sun_color"), 1, glm::value_ptr(s.sun_color));
    glUniform3fv(loc("u_absorption"), 1, glm::value_ptr(s.water_absorption));
    glUniform3fv(loc("u_scatter_color"), 1, glm::value_ptr(s.water_scatter_color));
    glUniform3fv(loc("u_shallow_color"), 1, glm::value_ptr(s.water_shallow_color));
    glUniform1f(loc("u_glint_power"), s.glint_power);
    glUniform3fv(loc("u_ground_color"), 1, glm::value_ptr(s.ground_color));
    glUniform1f(loc("u_ripple_frequency"), 40.0f);  // as the ground pass
  }
  glUseProgram(0);

  mesh_.create();
  constexpr auto kStride = static_cast<GLsizei>(sizeof(OceanVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<void*>(offsetof(OceanVertex, px)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<void*>(offsetof(OceanVertex, depth)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<void*>(offsetof(OceanVertex, x_lo)));
  glBindVertexArray(0);
  return Status::Ok();
}

void OceanPass::set_ground(const GroundDesc& ground) {
  std::vector<OceanVertex> vertices;
  std::vector<uint32_t> indices;
  if (ground.surroundings) {
    // Cells small near the wave and widening to the horizon (ground_mesh.hpp), so the
    // depth test and the interpolated ray stay precise where they show.
    const float shore_x = ground.profile.empty() ? ground.ocean_inner_x + 1.0f
                                                 : ground.profile.back().x * ground.world_scale;
    const float step = ground.z_max - ground.z_min;
    const std::vector<float> x =
        widening_breaks(ground.ocean_inner_x, std::max(shore_x, ground.ocean_inner_x + 1e-3f), step,
                        ground.reach, 4);
    const std::vector<float> z = widening_breaks(ground.z_min, ground.z_max, step, ground.reach, 4);
    build_ocean_sheet(world_bed(ground), x, z, sheet_level(ground), ground.ocean_inner_x,
                      ground.z_min, ground.z_max, vertices, indices);
  }
  mesh_.upload(vertices.data(), vertices.size() * sizeof(OceanVertex), indices.data(),
               static_cast<uint32_t>(indices.size()));
}

void OceanPass::draw(const FrameContext& frame, const RenderToggles& toggles) const {
  if (mesh_.index_count() == 0 || toggles.wireframe) return;
  const Program& p = toggles.refraction ? full_ : lean_;
  glUseProgram(p.id);
  glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniform3fv(p.eye, 1, glm::value_ptr(frame.eye));
  // The view matrix's third row is the camera's -forward.
  const glm::vec3 forward(-frame.view[0][2], -frame.view[1][2], -frame.view[2][2]);
  glUniform3fv(p.forward, 1, glm::value_ptr(forward));
  mesh_.draw();
}

}  // namespace breakwave::engine::detail
