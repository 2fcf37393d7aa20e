// The ground or wharf mesh: a 2D profile extruded along z.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/asset.hpp"

namespace breakwave::engine::detail {

struct GroundVertex {
  float px, py, pz;
  float nx, ny, nz;
};

// Four vertices and two triangles per profile segment, with the segment's own normal
// (so a wharf's wall and deck keep a sharp edge). The normal is the profile tangent turned
// left: up for a floor running along +x, towards -x (the water) for a wall rising at the
// shore end. Degenerate (zero-length) segments are skipped.
void build_ground_mesh(std::span<const Vec2f> profile, float scale, float z_min, float z_max,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices);

}  // namespace breakwave::engine::detail
