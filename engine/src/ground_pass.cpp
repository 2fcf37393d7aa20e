// Pass 1: the ground.
#include "ground_pass.hpp"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "ground_mesh.hpp"
#include "shader_program.hpp"

namespace breakwave::engine::detail {

GroundPass::~GroundPass() {
  if (program_) glDeleteProgram(program_);
}

Status GroundPass::create(const RendererSettings& settings) {
  Result<GLuint> program = build_program({"ground.vert.glsl"}, {"ground.frag.glsl"});
  if (!program) return program.status();
  program_ = program.value();
  view_proj_ = glGetUniformLocation(program_, "u_view_proj");
  sun_dir_ = glGetUniformLocation(program_, "u_sun_dir");
  glUseProgram(program_);  // fixed at create
  glUniform3fv(glGetUniformLocation(program_, "u_sun_color"), 1,
               glm::value_ptr(settings.sun_color));
  glUniform3fv(glGetUniformLocation(program_, "u_ground_color"), 1,
               glm::value_ptr(settings.ground_color));
  glUniform1f(glGetUniformLocation(program_, "u_ripple_frequency"), 40.0f);
  glUseProgram(0);

  mesh_.create();
  constexpr auto kStride = static_cast<GLsizei>(sizeof(GroundVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<void*>(offsetof(GroundVertex, px)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<void*>(offsetof(GroundVertex, nx)));
  glBindVertexArray(0);
  return Status::Ok();
}

void GroundPass::set_ground(const GroundDesc& ground) {
  std::vector<GroundVertex> vertices;  // once per ground, not per frame
  std::vector<uint32_t> indices;
  if (ground.surroundings) {
    // The profile run on flat offshore and inland, extruded over z bands that widen from
    // the slab to the horizon (ground_mesh.hpp). (Keeping only the shallows beside the
    // slab saved a third of this pass but left a visible edge where the deep bed ended.)
    std::vector<Vec2f> world;
    for (const Vec2f& p : ground.profile)
      world.push_back({p.x * ground.world_scale, p.y * ground.world_scale});
    const float step = ground.z_max - ground.z_min;
    const std::vector<float> z = widening_breaks(ground.z_min, ground.z_max, step, ground.reach, 1);
    build_ground_mesh(continued_profile(shore_profile(world, ground.run_up_x, ground.wave_height),
                                        step, ground.reach),
                      1.0f, z, vertices, indices);
  } else {
    build_ground_mesh(ground.profile, ground.world_scale, ground.z_min, ground.z_max, vertices,
                      indices);
  }
  mesh_.upload(vertices.data(), vertices.size() * sizeof(vertices[0]), indices.data(),
               static_cast<uint32_t>(indices.size()));
}

void GroundPass::draw(const FrameContext& frame) const {
  if (mesh_.index_count() == 0) return;
  glUseProgram(program_);
  glUniformMatrix4fv(view_proj_, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniform3fv(sun_dir_, 1, glm::value_ptr(frame.sun));
  mesh_.draw();
}

}  // namespace breakwave::engine::detail
