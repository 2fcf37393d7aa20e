// Pass 4: the ocean around the wave: a still-water sheet to the horizon outside the wave's
// footprint and the dry land, over the bed (the ground pass's, ground_pass.hpp). Its own
// program (shaders/ocean.frag.glsl) shades it as the wave's water is shaded where that lies
// flat at still water, and shades the bed it sees through the water itself, so the ground
// under it is not drawn and no copy of the scene is read. Drawn after the wave so the depth
// test drops what the wave hides.
#pragma once

#include <span>
#include <vector>

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "mesh_buffers.hpp"

namespace breakwave::engine::detail {

struct OceanVertex {
  float px, py, pz;
  float depth;  // [m] of the bed below the sheet here
  float slope;  // dy/dx of the bed's segment under this vertex's cell
  // The ends of that segment and the slopes of the bed beyond them (a view ray may cross
  // one before it meets the bed); a vertical segment's slope is +-kWallSlope.
  float x_lo, slope_lo, x_hi, slope_hi;
};
inline constexpr float kWallSlope = 1.0e4f;

// The sheet at height `level` over `bed` (world units, x not decreasing) in cells between
// consecutive x of x_breaks, the bed's points and the bed's crossings of the level (so
// the bed under a cell is one segment, which the cell's vertices carry), and z_breaks,
// within the bed's x range. Left out: cells where the bed is above the level (land) and
// those in the wave's footprint x >= inner_x, z in [z_min, z_max].
void build_ocean_sheet(std::span<const Vec2f> bed, std::span<const float> x_breaks,
                       std::span<const float> z_breaks, float level, float inner_x, float z_min,
                       float z_max, std::vector<OceanVertex>& vertices,
                       std::vector<uint32_t>& indices);

class OceanPass {
 public:
  OceanPass() = default;
  ~OceanPass();
  OceanPass(const OceanPass&) = delete;
  OceanPass& operator=(const OceanPass&) = delete;

  Status create(const RendererSettings& settings);
  // Builds the sheet for `ground` (none without surroundings).
  void set_ground(const GroundDesc& ground);
  bool empty() const { return mesh_.index_count() == 0; }
  void draw(const FrameContext& frame, const RenderToggles& toggles) const;

 private:
  struct Program {
    GLuint id = 0;
    GLint view_proj = -1, eye = -1, forward = -1;
  };
  // A cell of the sheet (6 indices, in index order) and what decides, per frame, whether
  // its bed can show: where it cannot, the lean program gives the same colour for less.
  struct Cell {
    float x0, x1, z0, z1;
    float depth;  // of the bed, where `level` (the bed under the cell and beyond it is flat)
    bool level;
  };
  void use(const Program& p, const FrameContext& frame) const;

  Program full_, lean_;  // seeing the bed, or the lean path's deep-water colour
  MeshBuffers mesh_;
  std::vector<Cell> cells_;
  float sheet_ = 0.0f, see_through_ = 0.0f;
  // Per frame, reused: runs of cells for glMultiDrawElements, [0] full, [1] lean.
  mutable std::vector<GLsizei> counts_[2];
  mutable std::vector<const void*> offsets_[2];
};

}  // namespace breakwave::engine::detail
