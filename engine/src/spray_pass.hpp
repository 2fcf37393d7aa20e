// Pass 6: spray as soft point sprites (Gaussian falloff, size and opacity from each
// SpraySprite), depth-tested against the scene but not writing depth, blended over.
#pragma once

#include <optional>

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "gpu_buffer.hpp"

namespace breakwave::engine::detail {

class SprayPass {
 public:
  SprayPass() = default;
  ~SprayPass();
  SprayPass(const SprayPass&) = delete;
  SprayPass& operator=(const SprayPass&) = delete;

  Status create(const RendererSettings& settings);
  void upload(const FrameGeometry& geometry);
  uint32_t sprites() const { return count_; }
  void draw(const FrameContext& frame) const;

 private:
  GLuint program_ = 0, vao_ = 0;
  GLint view_proj_ = -1, pixels_per_unit_ = -1;
  std::optional<GrowingBuffer> buffer_;
  uint32_t count_ = 0;
};

}  // namespace breakwave::engine::detail
