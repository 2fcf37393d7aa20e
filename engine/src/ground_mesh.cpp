// The ground or wharf mesh: a 2D profile extruded along z.
#include "ground_mesh.hpp"

#include <cmath>

namespace breakwave::engine::detail {

void build_ground_mesh(std::span<const Vec2f> profile, float scale, float z_min, float z_max,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices) {
  vertices.clear();
  indices.clear();
  for (size_t i = 1; i < profile.size(); ++i) {
    const float x0 = profile[i - 1].x * scale, y0 = profile[i - 1].y * scale;
    const float x1 = profile[i].x * scale, y1 = profile[i].y * scale;
    const float dx = x1 - x0, dy = y1 - y0;
    const float length = std::sqrt(dx * dx + dy * dy);
    if (!(length > 0.0f)) continue;
    const float nx = -dy / length, ny = dx / length;
    const auto base = static_cast<uint32_t>(vertices.size());
    vertices.push_back({x0, y0, z_min, nx, ny, 0.0f});
    vertices.push_back({x1, y1, z_min, nx, ny, 0.0f});
    vertices.push_back({x1, y1, z_max, nx, ny, 0.0f});
    vertices.push_back({x0, y0, z_max, nx, ny, 0.0f});
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + k);
  }
}

}  // namespace breakwave::engine::detail
