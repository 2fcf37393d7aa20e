// Pass 5: the sky background.
#include "sky_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "shader_program.hpp"

namespace breakwave::engine::detail {

int first_sky_row(const glm::mat3& world_from_view, const glm::mat4& proj, int height) {
  // Along a row the view rays rise towards the left and right edges, so the row is tested
  // at its centre and both edges.
  for (int row = 0; row < height; ++row) {
    const float v =
        (2.0f * (static_cast<float>(row) + 1.0f)) / static_cast<float>(height) - 1.0f;  // row top
    for (float u : {-1.0f, 0.0f, 1.0f}) {
      const glm::vec3 d =
          glm::normalize(world_from_view * glm::vec3(u / proj[0][0], v / proj[1][1], -1.0f));
      if (d.y > -kSkyFlatBelow) return row;
    }
  }
  return height;
}

SkyPass::~SkyPass() {
  if (program_) glDeleteProgram(program_);
  if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

Status SkyPass::create(const RendererSettings& settings) {
  Result<GLuint> program = build_program(
      {"fullscreen.vert.glsl"}, {"version330.glsl", "sky_common.glsl", "sky_background.frag.glsl"});
  if (!program) return program.status();
  program_ = program.value();
  world_from_view_ = glGetUniformLocation(program_, "u_world_from_view");
  inv_proj_scale_ = glGetUniformLocation(program_, "u_inv_proj_scale");
  const glm::vec3 sun = glm::normalize(settings.sun_direction);
  glUseProgram(program_);  // the sun is fixed at create
  glUniform3fv(glGetUniformLocation(program_, "u_sun_dir"), 1, glm::value_ptr(sun));
  glUniform3fv(glGetUniformLocation(program_, "u_sun_color"), 1,
               glm::value_ptr(settings.sun_color));
  glUseProgram(0);
  glGenVertexArrays(1, &empty_vao_);
  return Status::Ok();
}

void SkyPass::draw(const FrameContext& frame) const {
  const glm::mat3 world_from_view = glm::transpose(glm::mat3(frame.view));  // inverse of a rotation
  const int sky_row = first_sky_row(world_from_view, frame.proj, frame.height);
  if (sky_row >= frame.height) return;
  glUseProgram(program_);
  glUniformMatrix3fv(world_from_view_, 1, GL_FALSE, glm::value_ptr(world_from_view));
  glUniform2f(inv_proj_scale_, 1.0f / frame.proj[0][0], 1.0f / frame.proj[1][1]);
  glDepthMask(GL_FALSE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, sky_row, frame.width, frame.height - sky_row);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
}

}  // namespace breakwave::engine::detail
