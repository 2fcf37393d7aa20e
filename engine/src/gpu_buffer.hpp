// A GL buffer that is reused every frame: it is reallocated only when a frame needs more
// bytes than any before (growing by half again, so a slowly growing size reallocates
// rarely), otherwise the data is copied into the existing storage.
#pragma once

#include <cstddef>

#include "gl_api.hpp"

namespace breakwave::engine::detail {

// Enables vertex attribute `index` of the bound vertex array: `components` floats at byte
// `offset` of each `stride`-byte vertex of the bound array buffer.
inline void float_attribute(GLuint index, GLint components, size_t stride, size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                        reinterpret_cast<void*>(offset));
}

class GrowingBuffer {
 public:
  explicit GrowingBuffer(GLenum target) : target_(target) { glGenBuffers(1, &id_); }
  ~GrowingBuffer() { glDeleteBuffers(1, &id_); }
  GrowingBuffer(const GrowingBuffer&) = delete;
  GrowingBuffer& operator=(const GrowingBuffer&) = delete;

  GLuint id() const { return id_; }
  size_t capacity() const { return capacity_; }

  // Binds the buffer and copies `bytes` bytes of `data` to its start.
  void upload(const void* data, size_t bytes) {
    glBindBuffer(target_, id_);
    if (bytes > capacity_) {
      capacity_ = bytes > capacity_ + capacity_ / 2 ? bytes : capacity_ + capacity_ / 2;
      glBufferData(target_, static_cast<GLsizeiptr>(capacity_), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes > 0) glBufferSubData(target_, 0, static_cast<GLsizeiptr>(bytes), data);
  }

 private:
  GLenum target_;
  GLuint id_ = 0;
  size_t capacity_ = 0;
};

}  // namespace breakwave::engine::detail
