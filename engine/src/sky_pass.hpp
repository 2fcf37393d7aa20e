// Pass 5: the sky background, per pixel from the procedural sky (shaders/sky_common.glsl),
// only on the rows that can see sky above its flat lower part, and only where nothing was
// drawn (it sits at the far plane).
#pragma once

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "gl_api.hpp"

namespace breakwave::engine::detail {

// The procedural sky is the flat colour kSkyBelow for every direction more than
// kSkyFlatBelow (in y of the unit direction) below the horizon; the renderer clears to it.
inline constexpr float kSkyFlatBelow = 1.0f / 6.0f;
inline constexpr glm::vec3 kSkyBelow{0.20f, 0.30f, 0.36f};

// The lowest framebuffer row whose pixels may see sky above the flat part, for a camera
// without roll (the orbit camera's lookAt keeps +y up).
int first_sky_row(const glm::mat3& world_from_view, const glm::mat4& proj, int height);

class SkyPass {
 public:
  SkyPass() = default;
  ~SkyPass();
  SkyPass(const SkyPass&) = delete;
  SkyPass& operator=(const SkyPass&) = delete;

  Status create(const RendererSettings& settings);
  void draw(const FrameContext& frame) const;

 private:
  GLuint program_ = 0;
  GLuint empty_vao_ = 0;  // the full-screen triangle needs a bound VAO but no attributes
  GLint world_from_view_ = -1, inv_proj_scale_ = -1;
};

}  // namespace breakwave::engine::detail
