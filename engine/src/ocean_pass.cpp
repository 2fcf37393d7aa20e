// Pass 4: the ocean around the wave.
#include "ocean_pass.hpp"

#include <algorithm>
#include <vector>

#include "ground_mesh.hpp"

namespace breakwave::engine::detail {

void OceanPass::create() {
  mesh_.create();
  bind_surface_vertex_layout();
  glBindVertexArray(0);
}

void OceanPass::set_ground(const GroundDesc& ground) {
  std::vector<SurfaceVertex> vertices;
  std::vector<uint32_t> indices;
  if (ground.surroundings) {
    // The sheet sits a hair below still water, so where it meets the wave's offshore edge
    // (which moves with the paddle) the wave wins the depth test instead of flickering.
    const float below = 0.002f * ground.wave_height;
    const float shore_x = ground.profile.empty() ? ground.ocean_inner_x + 1.0f
                                                 : ground.profile.back().x * ground.world_scale;
    const float step = ground.z_max - ground.z_min;
    const std::vector<float> x =
        widening_breaks(ground.ocean_inner_x, std::max(shore_x, ground.ocean_inner_x + 1e-3f), step,
                        ground.reach, 4);
    const std::vector<float> z = widening_breaks(ground.z_min, ground.z_max, step, ground.reach, 4);
    build_ocean_mesh(x, z, ground.still_water_y - below, ground.ocean_inner_x, ground.z_min,
                     ground.z_max, vertices, indices);
  }
  mesh_.upload(vertices.data(), vertices.size() * sizeof(SurfaceVertex), indices.data(),
               static_cast<uint32_t>(indices.size()));
}

void OceanPass::draw(const FrameContext& frame, const RenderToggles& toggles,
                     const WaterPass& water, const WaterInputs& inputs) const {
  if (mesh_.index_count() == 0 || toggles.wireframe) return;
  water.use(frame, toggles, inputs, true);
  mesh_.draw();
}

}  // namespace breakwave::engine::detail
