// What every pass of one Renderer::draw() reads: the camera's matrices and the sun.
#pragma once

#include <glm/glm.hpp>

namespace breakwave::engine::detail {

struct FrameContext {
  glm::mat4 view{1.0f}, proj{1.0f}, view_proj{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 sun{0.0f, 1.0f, 0.0f};  // unit, towards the sun
  int width = 1, height = 1;
  float near_plane = 0.05f, far_plane = 500.0f;
};

}  // namespace breakwave::engine::detail
