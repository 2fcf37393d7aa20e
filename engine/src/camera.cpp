// An orbit camera around a target point, and the runtime View it implies.
#include "breakwave/engine/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace breakwave::engine {

glm::vec3 OrbitCamera::eye() const {
  const float c = std::cos(pitch);
  return target + distance * glm::vec3(c * std::sin(yaw), std::sin(pitch), c * std::cos(yaw));
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0.0f, 1.0f, 0.0f)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(fov_y, aspect, near_plane, far_plane);
}

OrbitCamera frame_bounds(const glm::vec3& lo, const glm::vec3& hi) {
  OrbitCamera camera;
  camera.target = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);
  // The bounding sphere fits the vertical field of view (and the wider horizontal one).
  camera.distance = std::max(radius / std::sin(0.5f * camera.fov_y), 0.5f);
  camera.near_plane = std::max(camera.distance * 0.01f, 0.01f);
  camera.far_plane = camera.distance * 60.0f;
  return camera;
}

bool geometry_bounds(const FrameGeometry& geometry, glm::vec3& lo, glm::vec3& hi) {
  if (geometry.vertices.empty()) return false;
  lo = hi = glm::vec3(geometry.vertices[0].px, geometry.vertices[0].py, geometry.vertices[0].pz);
  for (const SurfaceVertex& v : geometry.vertices) {
    const glm::vec3 p(v.px, v.py, v.pz);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return true;
}

View make_view(const OrbitCamera& camera, float aspect, bool cull) {
  View view;
  const glm::mat4 m = camera.projection(aspect) * camera.view();
  std::copy_n(glm::value_ptr(m), 16, view.view_projection.begin());  // glm is column-major too
  const glm::vec3 e = camera.eye();
  view.eye = {e.x, e.y, e.z};
  view.cull = cull;
  return view;
}

}  // namespace breakwave::engine
