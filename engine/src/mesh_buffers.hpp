// An indexed triangle mesh on the GPU: a vertex array with its vertex and element
// buffers, reused as the mesh changes (GrowingBuffer), drawn with one call.
#pragma once

#include <cstdint>
#include <optional>

#include "gl_api.hpp"
#include "gpu_buffer.hpp"

namespace breakwave::engine::detail {

class MeshBuffers {
 public:
  MeshBuffers() = default;
  ~MeshBuffers() {
    if (vao_) glDeleteVertexArrays(1, &vao_);
  }
  MeshBuffers(const MeshBuffers&) = delete;
  MeshBuffers& operator=(const MeshBuffers&) = delete;

  // Makes the buffers and leaves the vertex array bound with both buffers attached, for the
  // caller's float_attribute calls; unbind it after.
  void create() {
    vertices_.emplace(GL_ARRAY_BUFFER);
    indices_.emplace(GL_ELEMENT_ARRAY_BUFFER);
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_->id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_->id());
  }
  void upload(const void* vertices, size_t vertex_bytes, const uint32_t* indices,
              uint32_t index_count) {
    glBindVertexArray(vao_);  // the element buffer is vertex-array state
    vertices_->upload(vertices, vertex_bytes);
    indices_->upload(indices, index_count * sizeof(uint32_t));
    glBindVertexArray(0);
    index_count_ = index_count;
  }
  uint32_t index_count() const { return index_count_; }
  // Binds the vertex array, for draws of parts of the mesh.
  void bind() const { glBindVertexArray(vao_); }
  // Draws `count` indices from index `first`.
  void draw_range(uint32_t first, uint32_t count) const {
    if (count == 0) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(size_t(first) * sizeof(uint32_t)));
  }
  // Binds the vertex array (for draws of the same mesh with other programs) and draws.
  void draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  }

 private:
  GLuint vao_ = 0;
  std::optional<GrowingBuffer> vertices_, indices_;
  uint32_t index_count_ = 0;
};

}  // namespace breakwave::engine::detail
