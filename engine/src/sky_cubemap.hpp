// The environment: a procedural sky with a sun, rendered once into a cube map.
#pragma once

#include <glm/glm.hpp>

#include "breakwave/status.hpp"
#include "gl_api.hpp"

namespace breakwave::engine::detail {

// Renders the six faces (size x size texels each) and returns the cube-map texture.
// Leaves the framebuffer binding at 0 and the viewport changed.
Result<GLuint> make_sky_cubemap(int size, const glm::vec3& sun_direction, const glm::vec3& sun_color,
                                GLuint empty_vertex_array);

}  // namespace breakwave::engine::detail
