// Where a box of the world lies on the screen (frame_context.hpp).
#include "frame_context.hpp"

#include <algorithm>
#include <cmath>

namespace breakwave::engine::detail {

std::optional<ScreenRect> screen_rect(const FrameContext& frame, const glm::vec3& lo,
                                      const glm::vec3& hi, float margin) {
  const glm::vec2 size(static_cast<float>(frame.width), static_cast<float>(frame.height));
  glm::vec2 a(1e30f), b(-1e30f);
  float nearest = 1e30f;
  for (int c = 0; c < 8; ++c) {  // the projection of a box lies within its corners'
    const glm::vec4 clip = frame.view_proj * glm::vec4(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y,
                                                       c & 4 ? hi.z : lo.z, 1.0f);
    if (!(clip.w > frame.near_plane)) return std::nullopt;  // w: the view depth
    const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
    a = glm::min(a, pixel);
    b = glm::max(b, pixel);
    nearest = std::min(nearest, clip.w);
  }
  ScreenRect r;
  r.x0 = std::clamp(static_cast<int>(std::floor(a.x - margin)), 0, frame.width);
  r.y0 = std::clamp(static_cast<int>(std::floor(a.y - margin)), 0, frame.height);
  r.x1 = std::clamp(static_cast<int>(std::ceil(b.x + margin)), 0, frame.width);
  r.y1 = std::clamp(static_cast<int>(std::ceil(b.y + margin)), 0, frame.height);
  r.nearest = nearest;
  return r;
}

}  // namespace breakwave::engine::detail
