// Pass 6: spray.
#include "spray_pass.hpp"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "shader_program.hpp"

namespace breakwave::engine::detail {

SprayPass::~SprayPass() {
  if (program_) glDeleteProgram(program_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

Status SprayPass::create(const RendererSettings& settings) {
  Result<GLuint> program = build_program({"spray.vert.glsl"}, {"spray.frag.glsl"});
  if (!program) return program.status();
  program_ = program.value();
  view_proj_ = glGetUniformLocation(program_, "u_view_proj");
  pixels_per_unit_ = glGetUniformLocation(program_, "u_pixels_per_unit");
  glUseProgram(program_);
  glUniform1f(glGetUniformLocation(program_, "u_max_point_size"), settings.max_point_size);
  glUseProgram(0);

  buffer_.emplace(GL_ARRAY_BUFFER);
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_->id());
  float_attribute(0, 4, sizeof(SpraySprite), offsetof(SpraySprite, x));
  float_attribute(1, 4, sizeof(SpraySprite), offsetof(SpraySprite, r));
  glBindVertexArray(0);
  return Status::Ok();
}

void SprayPass::upload(const FrameGeometry& geometry) {
  count_ = static_cast<uint32_t>(geometry.sprites.size());
  if (count_ > 0)
    buffer_->upload(geometry.sprites.data(), geometry.sprites.size() * sizeof(SpraySprite));
}

void SprayPass::draw(const FrameContext& frame) const {
  if (count_ == 0) return;
  glUseProgram(program_);
  glUniformMatrix4fv(view_proj_, 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  glUniform1f(pixels_per_unit_, 0.5f * static_cast<float>(frame.height) * frame.proj[1][1]);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count_));
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace breakwave::engine::detail
