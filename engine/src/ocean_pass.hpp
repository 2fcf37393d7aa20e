// Pass 4: the ocean around the wave: a still-water sheet to the horizon, outside the
// wave's footprint, shaded by the water pass's program (same reflection, refraction,
// Fresnel). Drawn after the wave so the depth test drops what the wave hides.
#pragma once

#include "breakwave/engine/renderer.hpp"
#include "frame_context.hpp"
#include "mesh_buffers.hpp"
#include "water_pass.hpp"

namespace breakwave::engine::detail {

class OceanPass {
 public:
  OceanPass() = default;
  OceanPass(const OceanPass&) = delete;
  OceanPass& operator=(const OceanPass&) = delete;

  void create();
  // Builds the sheet for `ground` (none without surroundings).
  void set_ground(const GroundDesc& ground);
  bool empty() const { return mesh_.index_count() == 0; }
  void draw(const FrameContext& frame, const RenderToggles& toggles, const WaterPass& water,
            const WaterInputs& inputs) const;

 private:
  MeshBuffers mesh_;
};

}  // namespace breakwave::engine::detail
