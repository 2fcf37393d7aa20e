// Pass 1: the ground (sand or wharf) from the asset's profile, and with surroundings the
// beach continued beyond the slab to the horizon. The ocean pass shades the bed it covers
// itself, so only the ground above its sheet and the bed near the wave (which the wave's
// water shows through) are drawn first; the rest of the bed is drawn after the ocean
// (draw_under_sheet), where it can show only through the wave's footprint where the wave
// has no water: it is drawn in the footprint's rectangle on the screen, and the depth test
// keeps only what the ocean does not cover.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "ground_mesh.hpp"
#include "mesh_buffers.hpp"

namespace breakwave::engine::detail {

// With surroundings: the bed under the world, the asset's profile in world units continued
// flat offshore and inland out to the reach (ground_mesh.hpp's continued_profile), and the
// height of the ocean's sheet, a hair below still water so that where the sheet meets the
// wave's offshore edge (which moves with the paddle) the wave wins the depth test.
std::vector<Vec2f> world_bed(const GroundDesc& ground);
float sheet_level(const GroundDesc& ground);

// `bed` with a point added where it crosses `level` and at `x` (where inside it), so each
// segment is wholly above or below the level and on one side of x.
std::vector<Vec2f> split_bed(std::span<const Vec2f> bed, float level, float x);

// How far [m] from the wave the bed can show through the wave's water: where the least
// absorbed channel's transmittance exp(-absorption * thickness) is under 1/256, with a
// quarter more for rays off the view axis (the thickness is a difference of view depths).
float see_through_distance(const glm::vec3& absorption);

// The world's ground (with surroundings): the bed extruded over z bands, as two meshes.
// `shown`: the cells above the sheet and those near the wave (within the see-through
// distance of its footprint), which the wave's water may show; `under_sheet`: the rest,
// which only the wave's footprint can show where the wave has no water (`footprint`: its
// rectangle at the sheet over wet bed, x and z from the first corner to the second).
struct GroundMesh {
  std::vector<GroundVertex> vertices;
  std::vector<uint32_t> indices;
};
struct WorldGround {
  GroundMesh shown, under_sheet;
  std::array<glm::vec3, 2> footprint{};
};
WorldGround build_world_ground(const GroundDesc& ground, float see_through);

class GroundPass {
 public:
  GroundPass() = default;
  ~GroundPass();
  GroundPass(const GroundPass&) = delete;
  GroundPass& operator=(const GroundPass&) = delete;

  Status create(const RendererSettings& settings);
  void set_ground(const GroundDesc& ground);
  void draw(const FrameContext& frame) const { draw(frame, shown_); }
  void draw_under_sheet(const FrameContext& frame) const;

 private:
  void draw(const FrameContext& frame, const MeshBuffers& mesh) const;

  GLuint program_ = 0;
  GLint view_proj_ = -1;
  float see_through_ = 0.0f;
  MeshBuffers shown_, under_sheet_;
  std::array<glm::vec3, 2> footprint_{};  // WorldGround::footprint
};

}  // namespace breakwave::engine::detail
