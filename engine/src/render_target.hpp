// An offscreen framebuffer with a colour and a depth texture, both readable by shaders.
#pragma once

#include "breakwave/status.hpp"
#include "gl_api.hpp"

namespace breakwave::engine::detail {

class RenderTarget {
 public:
  RenderTarget() = default;
  ~RenderTarget() { release(); }
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // (Re)creates the attachments at the given size; RGBA8 colour, 24-bit depth.
  Status resize(int width, int height);
  GLuint framebuffer() const { return framebuffer_; }
  GLuint color() const { return color_; }
  GLuint depth() const { return depth_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace breakwave::engine::detail
