// Pass 1: the ground (sand or wharf) from the asset's profile, and with surroundings the
// beach continued beyond the slab to the horizon.
#pragma once

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "mesh_buffers.hpp"

namespace breakwave::engine::detail {

class GroundPass {
 public:
  GroundPass() = default;
  ~GroundPass();
  GroundPass(const GroundPass&) = delete;
  GroundPass& operator=(const GroundPass&) = delete;

  Status create(const RendererSettings& settings);
  void set_ground(const GroundDesc& ground);
  void draw(const FrameContext& frame) const;

 private:
  GLuint program_ = 0;
  GLint view_proj_ = -1, sun_dir_ = -1;
  MeshBuffers mesh_;
};

}  // namespace breakwave::engine::detail
