// What every pass of one Renderer::draw() reads: the camera's matrices and the sun; and where
// a box of the world lies on its screen.
#pragma once

#include <glm/glm.hpp>
#include <optional>

namespace breakwave::engine::detail {

struct FrameContext {
  glm::mat4 view{1.0f}, proj{1.0f}, view_proj{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 sun{0.0f, 1.0f, 0.0f};  // unit, towards the sun
  int width = 1, height = 1;
  float near_plane = 0.05f, far_plane = 500.0f;
  // The camera's unit view direction (the view matrix's third row is -forward).
  glm::vec3 forward() const { return {-view[0][2], -view[1][2], -view[2][2]}; }
};

// The screen rectangle of the world box [lo, hi]: pixels x0 <= x < x1, y0 <= y < y1 (GL's
// rows, bottom first), clamped to the frame, and the least view depth of the box [m].
struct ScreenRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float nearest = 0.0f;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// The rectangle that holds the box's projection grown by `margin` pixels on each side;
// nothing where a corner of the box is not in front of the near plane (the box may then
// cover any part of the screen).
std::optional<ScreenRect> screen_rect(const FrameContext& frame, const glm::vec3& lo,
                                      const glm::vec3& hi, float margin);

}  // namespace breakwave::engine::detail
