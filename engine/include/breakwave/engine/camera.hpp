// An orbit camera around a target point, and the runtime View it implies.
#pragma once

#include <glm/glm.hpp>

#include "breakwave/frame_geometry.hpp"
#include "breakwave/wave_instance.hpp"

namespace breakwave::engine {

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float yaw = 0.6f;        // [rad] around +y, 0 looks along -z
  float pitch = 0.35f;     // [rad] above the horizon
  float distance = 5.0f;   // [m] from the target
  float fov_y = 0.87f;     // [rad] vertical field of view (50 degrees)
  float near_plane = 0.05f;
  float far_plane = 500.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

// Points the camera at a wave whose surface spans `lo`..`hi`, seen at an angle from the
// shore side, far enough back for the whole box to fit.
OrbitCamera frame_bounds(const glm::vec3& lo, const glm::vec3& hi);

// Bounding box of a frame's surface vertices; false if it has none.
bool geometry_bounds(const FrameGeometry& geometry, glm::vec3& lo, glm::vec3& hi);

// The runtime's View for culling and distance LOD.
View make_view(const OrbitCamera& camera, float aspect, bool cull = true);

}  // namespace breakwave::engine
