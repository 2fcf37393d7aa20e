// An offscreen framebuffer with a colour and a depth texture, both readable by shaders.
#include "render_target.hpp"

#include <string>

namespace breakwave::engine::detail {
namespace {

GLuint make_texture(GLint internal_format, GLenum format, GLenum type, int width, int height) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, nullptr);
  // Nearest: refraction reads texel-exact scene colour and depth; no mipmaps.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return tex;
}

}  // namespace

Status RenderTarget::resize(int width, int height) {
  if (width < 1 || height < 1)
    return Status(StatusCode::invalid_argument,
                  "render target size " + std::to_string(width) + "x" + std::to_string(height) + " must be at least 1x1");
  release();
  color_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  depth_ = make_texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
  GLenum state = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (state != GL_FRAMEBUFFER_COMPLETE) {
    release();
    return Status(StatusCode::internal, "offscreen framebuffer incomplete (status 0x" +
                                            std::to_string(state) + ")");
  }
  width_ = width;
  height_ = height;
  return Status::Ok();
}

void RenderTarget::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteTextures(1, &color_);
  if (depth_) glDeleteTextures(1, &depth_);
  framebuffer_ = color_ = depth_ = 0;
  width_ = height_ = 0;
}

}  // namespace breakwave::engine::detail
