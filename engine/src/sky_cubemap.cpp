// The environment: a procedural sky with a sun, rendered once into a cube map.
#include "sky_cubemap.hpp"

#include <string>

#include "shader_program.hpp"

namespace breakwave::engine::detail {

Result<GLuint> make_sky_cubemap(int size, const glm::vec3& sun_direction, const glm::vec3& sun_color,
                                GLuint empty_vertex_array) {
  if (size < 1 || size > 4096)
    return Status(StatusCode::invalid_argument,
                  "environment_size " + std::to_string(size) + " is outside [1, 4096]");
  // sky_common and the face shader carry no #version line, so the pieces can be joined.
  Result<GLuint> program = build_program({"fullscreen.vert.glsl"},
                                         {"version330.glsl", "sky_common.glsl", "sky_cube.frag.glsl"});
  if (!program) return program.status();

  GLuint cube = 0;
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  for (int face = 0; face < 6; ++face)
    glTexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_RGBA8, size, size, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, size, size);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(program.value());
  const glm::vec3 sun = glm::normalize(sun_direction);
  glUniform3f(glGetUniformLocation(program.value(), "u_sun_dir"), sun.x, sun.y, sun.z);
  glUniform3f(glGetUniformLocation(program.value(), "u_sun_color"), sun_color.x, sun_color.y, sun_color.z);
  glUniform1f(glGetUniformLocation(program.value(), "u_face_size"), static_cast<float>(size));
  const GLint face_location = glGetUniformLocation(program.value(), "u_face");
  glBindVertexArray(empty_vertex_array);
  Status status;
  for (int face = 0; face < 6 && status.ok(); ++face) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                           static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), cube, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      status = Status(StatusCode::internal, "cube-map face " + std::to_string(face) + " is not renderable");
    glUniform1i(face_location, face);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteProgram(program.value());
  if (!status.ok()) {
    glDeleteTextures(1, &cube);
    return status;
  }
  return cube;
}

}  // namespace breakwave::engine::detail
