// Compiling and linking the embedded GLSL programs.
#pragma once

#include <initializer_list>
#include <string_view>

#include "breakwave/status.hpp"
#include "gl_api.hpp"

namespace breakwave::engine::detail {

// The text of shaders/<name>, embedded at build time; nullptr if there is no such file.
const char* shader_source(std::string_view name);

// Builds a program whose vertex and fragment shaders are each the concatenation of the
// named embedded files (so shared GLSL can be pasted in front). Errors name the files and
// carry the driver's log.
Result<GLuint> build_program(std::initializer_list<std::string_view> vertex_files,
                             std::initializer_list<std::string_view> fragment_files);

}  // namespace breakwave::engine::detail
