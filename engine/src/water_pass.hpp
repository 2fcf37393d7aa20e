// Pass 3: the wave's water surface (and the wireframe / outline overlays). The ocean pass
// shades still water the same way in its own program (ocean.frag.glsl).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "mesh_buffers.hpp"

namespace breakwave::engine::detail {

constexpr int kGroundSamples = 128;  // water.vert.glsl's kGroundSamples

// The textures the refracting water reads.
struct WaterInputs {
  GLuint behind_color = 0, behind_depth = 0;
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
  // Copies the surface, nearest-first when `eye` is given (see Renderer::upload), sorted by
  // the terms each triangle's shading needs (none, the swash edge's, the foam's too).
  void upload(const FrameGeometry& geometry, const glm::vec3* eye);
  uint32_t triangles() const { return mesh_.index_count() / 3; }
  // The part of the screen the refracting water reads of the scene behind it (WaterInputs):
  // the rectangle of the surface's bounding box grown by the lookup's largest bend
  // (water.frag.glsl: tilt x refraction scale / view depth, the tilt at most 1); nothing
  // where the box reaches behind the eye (it may read anywhere). Empty without a surface.
  std::optional<ScreenRect> reads(const FrameContext& frame) const;

  void draw(const FrameContext& frame, const RenderToggles& toggles,
            const WaterInputs& inputs) const;

 private:
  struct Program {
    GLuint id = 0;
    GLint view_proj = -1, view = -1, eye = -1, sun_dir = -1, inv_viewport = -1, depth_params = -1,
          crest = -1, foam_scale = -1, ground = -1, ground_x = -1;
  };
  // Which terms a triangle's shading needs: none, the swash edge's, or also the foam's.
  enum class Kind : uint8_t { plain, swash, full };
  static constexpr int kKinds = 3;
  Program& program(Kind kind, bool lean) {
    return programs_[static_cast<size_t>(kind)][lean ? 1 : 0];
  }
  const Program& program(Kind kind, bool lean) const {
    return programs_[static_cast<size_t>(kind)][lean ? 1 : 0];
  }
  // Binds the shading program for `kind` (lean without refraction) with this frame's uniforms.
  void use(const FrameContext& frame, const RenderToggles& toggles, const WaterInputs& inputs,
           Kind kind) const;
  void draw_lines(const FrameContext& frame, float r, float g, float b) const;

  std::array<std::array<Program, 2>, kKinds> programs_{};  // [kind][lean]
  GLuint line_program_ = 0;
  GLint line_view_proj_ = -1, line_color_ = -1;
  MeshBuffers mesh_;
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // the uploaded surface's bounding box
  float refraction_scale_ = 0.0f;
  // The upload's triangles by kind (the plain part then holds all of them in draw order);
  // they grow once and are reused.
  std::vector<uint32_t> ordered_;            // the upload's indices, by kind
  std::array<uint32_t, kKinds> part_end_{};  // where each kind's indices end in the upload
  std::vector<Kind> vertex_kind_;            // what each vertex's shading needs
  std::vector<Kind> triangle_kind_;          // and each triangle's, in draw order
  float still_water_y_ = 0.0f, wave_height_ = 1.0f;
  // The ground profile as the shader has it (set_world), to find the swash film's triangles.
  float ground_height(float x) const;
  std::array<float, kGroundSamples> ground_{};
  float ground_x0_ = 0.0f, ground_per_metre_ = 0.0f;
  float swash_x_ = 1.0e30f;  // [m] shoreward of this x the swash film may show
  float swash_top_ = 0.0f;   // [m] the film's height above the ground where the fade ends
};

}  // namespace breakwave::engine::detail
