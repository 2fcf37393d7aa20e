// Pass 1: the ground.
#include "ground_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "ground_mesh.hpp"
#include "shader_program.hpp"

namespace breakwave::engine::detail {

std::vector<Vec2f> world_bed(const GroundDesc& ground) {
  std::vector<Vec2f> world;
  for (const Vec2f& p : ground.profile)
    world.push_back({p.x * ground.world_scale, p.y * ground.world_scale});
  // The baked profile where the water reaches, a believable shore beyond (ground_mesh.hpp).
  return continued_profile(shore_profile(world, ground.run_up_x, ground.wave_height),
                           ground.z_max - ground.z_min, ground.reach);
}

float sheet_level(const GroundDesc& ground) {
  return ground.still_water_y - 0.002f * ground.wave_height;
}

std::vector<Vec2f> split_bed(std::span<const Vec2f> bed, float level, float x) {
  std::vector<Vec2f> out;
  for (size_t i = 0; i < bed.size(); ++i) {
    if (i > 0) {
      const Vec2f p = bed[i - 1], q = bed[i];
      std::vector<Vec2f> inside;  // the added points strictly inside the segment, by x
      if ((p.y - level) * (q.y - level) < 0.0f)
        inside.push_back({p.x + (q.x - p.x) * (level - p.y) / (q.y - p.y), level});
      if (p.x < x && x < q.x) inside.push_back({x, p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x)});
      std::sort(inside.begin(), inside.end(), [](Vec2f a, Vec2f b) { return a.x < b.x; });
      out.insert(out.end(), inside.begin(), inside.end());
    }
    out.push_back(bed[i]);
  }
  return out;
}

float see_through_distance(const glm::vec3& absorption) {
  const float least = std::min({absorption.x, absorption.y, absorption.z});
  if (!(least > 0.0f)) return std::numeric_limits<float>::infinity();
  return 1.25f * std::log(256.0f) / least;
}

GroundPass::~GroundPass() {
  if (program_) glDeleteProgram(program_);
}

Status GroundPass::create(const RendererSettings& settings) {
  // sky_common.glsl declares the sun; ground_common.glsl shades.
  Result<GLuint> program = build_program(
      {"version330.glsl", "sky_common.glsl", "ground_common.glsl", "ground.vert.glsl"},
      {"version330.glsl", "sky_common.glsl", "ground_common.glsl", "ground.frag.glsl"});
  if (!program) return program.status();
  program_ = program.value();
  view_proj_ = glGetUniformLocation(program_, "u_view_proj");
  const glm::vec3 sun = glm::normalize(settings.sun_direction);
  glUseProgram(program_);  // fixed at create
  glUniform3fv(glGetUniformLocation(program_, "u_sun_dir"), 1, glm::value_ptr(sun));
  glUniform3fv(glGetUniformLocation(program_, "u_sun_color"), 1,
               glm::value_ptr(settings.sun_color));
  glUniform3fv(glGetUniformLocation(program_, "u_ground_color"), 1,
               glm::value_ptr(settings.ground_color));
  glUniform1f(glGetUniformLocation(program_, "u_ripple_frequency"), 40.0f);
  glUseProgram(0);
  see_through_ = see_through_distance(settings.water_absorption);

  for (MeshBuffers* mesh : {&shown_, &under_sheet_}) {
    mesh->create();
    float_attribute(0, 3, sizeof(GroundVertex), offsetof(GroundVertex, px));
    float_attribute(1, 3, sizeof(GroundVertex), offsetof(GroundVertex, nx));
  }
  glBindVertexArray(0);
  return Status::Ok();
}

WorldGround build_world_ground(const GroundDesc& ground, float see_through) {
  WorldGround w;
  const float sheet = sheet_level(ground);
  const float margin = std::min(see_through, ground.reach);
  const float near_x = ground.ocean_inner_x - margin;
  const std::vector<Vec2f> world = world_bed(ground);
  const std::vector<Vec2f> bed = split_bed(world, sheet, near_x);
  // Smooth shading on the dry shore (ground_mesh.hpp); the points split_bed added keep their
  // segments' own normals.
  const std::vector<Vec2f> smooth = smooth_normals(world, sheet);
  std::vector<Vec2f> normals;
  for (size_t i = 0, j = 0; i < bed.size(); ++i) {
    const bool kept = j < world.size() && bed[i] == world[j];
    normals.push_back(kept ? smooth[j++] : Vec2f{});
  }
  // z bands that widen from the slab to the horizon (ground_mesh.hpp), cut where the
  // near region ends.
  std::vector<float> z =
      widening_breaks(ground.z_min, ground.z_max, ground.z_max - ground.z_min, ground.reach, 1);
  const float near_z0 = ground.z_min - margin, near_z1 = ground.z_max + margin;
  const float z_lo = z.front(), z_hi = z.back();
  for (float b : {near_z0, near_z1})
    if (b > z_lo && b < z_hi) z.push_back(b);
  std::sort(z.begin(), z.end());
  z.erase(std::unique(z.begin(), z.end()), z.end());
  for (size_t k = 1; k < z.size(); ++k) {
    const bool near_z = z[k] > near_z0 && z[k - 1] < near_z1;
    for (size_t i = 1; i < bed.size(); ++i) {
      const bool wet = std::max(bed[i - 1].y, bed[i].y) <= sheet;
      GroundMesh& mesh = wet && !(near_z && bed[i].x > near_x) ? w.under_sheet : w.shown;
      build_ground_mesh(std::span(bed).subspan(i - 1, 2), 1.0f, std::span(z).subspan(k - 1, 2),
                        mesh.vertices, mesh.indices, std::span(normals).subspan(i - 1, 2));
    }
  }
  float wet_x = ground.ocean_inner_x;  // the footprint's end inland: where the bed leaves the sheet
  for (size_t i = 1; i < bed.size(); ++i)
    if (std::min(bed[i - 1].y, bed[i].y) < sheet) wet_x = std::max(wet_x, bed[i].x);
  w.footprint = {glm::vec3(ground.ocean_inner_x, sheet, ground.z_min),
                 glm::vec3(wet_x, sheet, ground.z_max)};
  return w;
}

void GroundPass::set_ground(const GroundDesc& ground) {
  WorldGround w;  // once per ground, not per frame
  if (ground.surroundings)
    w = build_world_ground(ground, see_through_);
  else
    build_ground_mesh(ground.profile, ground.world_scale, ground.z_min, ground.z_max,
                      w.shown.vertices, w.shown.indices);
  footprint_ = w.footprint;
  for (auto [mesh, data] : {std::pair{&shown_, &w.shown}, std::pair{&under_sheet_, &w.under_sheet}})
    mesh->upload(data->vertices.data(), data->vertices.size() * sizeof(GroundVertex),
                 data->indices.data(), static_cast<uint32_t>(data->indices.size()));
}

void GroundPass::draw_under_sheet(const FrameContext& frame) const {
  if (under_sheet_.index_count() == 0) return;
  // The footprint's rectangle on the screen (a pixel wider), or all of it where a corner
  // lies behind the eye.
  if (const std::optional<ScreenRect> r = screen_rect(frame, footprint_[0], footprint_[1], 1.0f)) {
    if (r->empty()) return;
    glEnable(GL_SCISSOR_TEST);
    glScissor(r->x0, r->y0, r->x1 - r->x0, r->y1 - r->y0);
  }
  draw(frame, under_sheet_);
  glDisable(GL_SCISSOR_TEST);
}

void GroundPass::draw(const FrameContext& frame, const MeshBuffers& mesh) const {
  if (mesh.index_count() == 0) return;
  glUseProgram(program_);
  glUniformMatrix4fv(view_proj_, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  mesh.draw();
}

}  // namespace breakwave::engine::detail
