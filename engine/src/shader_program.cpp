// Compiling and linking the embedded GLSL programs.
#include "shader_program.hpp"

#include <string>
#include <vector>

namespace breakwave::engine::detail {
namespace {

std::string join_names(std::initializer_list<std::string_view> files) {
  std::string names;
  for (std::string_view f : files) {
    if (!names.empty()) names += " + ";
    names += f;
  }
  return names;
}

Result<GLuint> compile(GLenum stage, std::initializer_list<std::string_view> files) {
  std::vector<const char*> texts;
  for (std::string_view f : files) {
    const char* text = shader_source(f);
    if (!text) return Status(StatusCode::internal, "shader " + std::string(f) + " is not embedded");
    texts.push_back(text);
  }
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, static_cast<GLsizei>(texts.size()), texts.data(), nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return Status(StatusCode::internal, "compiling " + join_names(files) + ": " + log);
  }
  return shader;
}

}  // namespace

Result<GLuint> build_program(std::initializer_list<std::string_view> vertex_files,
                             std::initializer_list<std::string_view> fragment_files) {
  Result<GLuint> vs = compile(GL_VERTEX_SHADER, vertex_files);
  if (!vs) return vs.status();
  Result<GLuint> fs = compile(GL_FRAGMENT_SHADER, fragment_files);
  if (!fs) {
    glDeleteShader(vs.value());
    return fs.status();
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs.value());
  glAttachShader(program, fs.value());
  glLinkProgram(program);
  glDeleteShader(vs.value());
  glDeleteShader(fs.value());
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return Status(StatusCode::internal,
                  "linking " + join_names(vertex_files) + " with " + join_names(fragment_files) + ": " + log);
  }
  return program;
}

}  // namespace breakwave::engine::detail
