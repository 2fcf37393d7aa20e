// Pass 3: the wave's water surface (and the wireframe / outline overlays). Its program
// also shades the ocean pass, so the two waters look alike.
#pragma once

#include <vector>

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "mesh_buffers.hpp"

namespace breakwave::engine::detail {

// The textures the refracting water reads.
struct WaterInputs {
  GLuint sky_cube = 0, behind_color = 0, behind_depth = 0;
};

// Attribute pointers 0..2 (position, normal, foam) for SurfaceVertex data in the bound
// GL_ARRAY_BUFFER, into the bound vertex array.
void bind_surface_vertex_layout();

class WaterPass {
 public:
  WaterPass() = default;
  ~WaterPass();
  WaterPass(const WaterPass&) = delete;
  WaterPass& operator=(const WaterPass&) = delete;

  Status create(const RendererSettings& settings);
  // The world: the still-water level and wave height [m] (the lip's crest cue, the foam's
  // size, the swash edge's fade height) and the ground profile the swash edge fades over.
  void set_world(const GroundDesc& ground);
  // Copies the surface, nearest-first when `eye` is given (see Renderer::upload).
  void upload(const FrameGeometry& geometry, const glm::vec3* eye);
  uint32_t triangles() const { return mesh_.index_count() / 3; }

  // Binds the shading program (lean without refraction; `flat` for the still-water
  // ocean, the same model without the terms that are zero there) with this frame's uniforms.
  void use(const FrameContext& frame, const RenderToggles& toggles, const WaterInputs& inputs,
           bool flat) const;
  void draw(const FrameContext& frame, const RenderToggles& toggles,
            const WaterInputs& inputs) const;

 private:
  struct Program {
    GLuint id = 0;
    GLint view_proj = -1, view = -1, eye = -1, sun_dir = -1, inv_viewport = -1, depth_params = -1,
          crest = -1, foam_scale = -1, ground = -1, ground_x = -1, swash_x = -1;
  };
  void draw_lines(const FrameContext& frame, float r, float g, float b) const;

  Program water_, lean_, flat_, flat_lean_;
  GLuint line_program_ = 0;
  GLint line_view_proj_ = -1, line_color_ = -1;
  MeshBuffers mesh_;
  std::vector<uint32_t> reversed_;  // nearest-first order; grows once, reused
  float still_water_y_ = 0.0f, wave_height_ = 1.0f;
};

}  // namespace breakwave::engine::detail
