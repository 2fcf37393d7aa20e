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
  float_attribute(0, 3, sizeof(OceanVertex), offsetof(OceanVertex, px));
  float_attribute(1, 2, sizeof(OceanVertex), offsetof(OceanVertex, depth));
  float_attribute(2, 4, sizeof(OceanVertex), offsetof(OceanVertex, x_lo));
  glBindVertexArray(0);
  see_through_ = see_through_distance(s.water_absorption);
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
    sheet_ = sheet_level(ground);
    build_ocean_sheet(world_bed(ground), x, z, sheet_, ground.ocean_inner_x, ground.z_min,
                      ground.z_max, vertices, indices);
  }
  cells_.clear();
  for (size_t c = 0; c + 6 <= indices.size(); c += 6) {  // {a, c, b, b, c, d}: a and d span it
    const OceanVertex &a = vertices[indices[c]], &d = vertices[indices[c + 5]];
    const bool level = a.slope == 0.0f && a.slope_lo == 0.0f && a.slope_hi == 0.0f;
    cells_.push_back({a.px, d.px, a.pz, d.pz, a.depth, level});
  }
  mesh_.upload(vertices.data(), vertices.size() * sizeof(OceanVertex), indices.data(),
               static_cast<uint32_t>(indices.size()));
}

void OceanPass::use(const Program& p, const FrameContext& frame) const {
  glUseProgram(p.id);
  glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniform3fv(p.eye, 1, glm::value_ptr(frame.eye));
  const glm::vec3 forward = frame.forward();
  glUniform3fv(p.forward, 1, glm::value_ptr(forward));
}

void OceanPass::draw(const FrameContext& frame, const RenderToggles& toggles) const {
  if (mesh_.index_count() == 0 || toggles.wireframe) return;
  const float height = frame.eye.y - sheet_;  // of the eye above the sheet
  if (!toggles.refraction || !(height > 0.0f)) {
    use(toggles.refraction ? full_ : lean_, frame);
    mesh_.draw();
    return;
  }
  // Over a level bed a view ray goes depth / height farther to the bed than to the sheet,
  // so the thickness it crosses is at least depth / height times the cell's least view
  // depth (view depth is linear: least at a corner). Where that is past the see-through
  // distance, the bed and the shallows' colour do not show (under 1/256): the lean
  // program's deep-water colour is the same picture.
  const glm::vec3 forward = frame.forward();
  const float base = forward.y * sheet_ - glm::dot(frame.eye, forward);
  for (int k = 0; k < 2; ++k) {
    counts_[k].clear();
    offsets_[k].clear();
  }
  int previous = -1;
  for (size_t c = 0; c < cells_.size(); ++c) {
    const Cell& cell = cells_[c];
    const float least_depth = base + std::min(forward.x * cell.x0, forward.x * cell.x1) +
                              std::min(forward.z * cell.z0, forward.z * cell.z1);
    const int lean = cell.level && cell.depth / height * least_depth > see_through_ ? 1 : 0;
    if (lean == previous) {
      counts_[lean].back() += 6;
    } else {
      counts_[lean].push_back(6);
      offsets_[lean].push_back(reinterpret_cast<const void*>(c * 6 * sizeof(uint32_t)));
    }
    previous = lean;
  }
  mesh_.bind();
  for (int k = 0; k < 2; ++k) {
    if (counts_[k].empty()) continue;
    use(k == 1 ? lean_ : full_, frame);
    glMultiDrawElements(GL_TRIANGLES, counts_[k].data(), GL_UNSIGNED_INT, offsets_[k].data(),
                        static_cast<GLsizei>(counts_[k].size()));
  }
}

}  // namespace breakwave::engine::detail
