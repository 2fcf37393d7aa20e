// The orbit camera and the View it gives the runtime.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/synthetic_wave.hpp"

namespace breakwave::engine {
namespace {

TEST(Camera, TargetProjectsToTheScreenCentre) {
  OrbitCamera c;
  c.target = {1, 2, 3};
  c.yaw = 1.1f;
  c.pitch = 0.4f;
  c.distance = 7;
  const glm::vec4 clip = c.projection(16.0f / 9.0f) * c.view() * glm::vec4(c.target, 1);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-5f);
  EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(c.eye() - c.target), 7.0f, 1e-4f);
  EXPECT_GT(c.eye().y, c.target.y);  // positive pitch looks down
}

TEST(Camera, ViewCarriesTheSameMatrixAndEye) {
  OrbitCamera c;
  const View v = make_view(c, 2.0f, false);
  const glm::mat4 m = c.projection(2.0f) * c.view();
  for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(v.view_projection[i], glm::value_ptr(m)[i]);
  EXPECT_FLOAT_EQ(v.eye[1], c.eye().y);
  EXPECT_FALSE(v.cull);
}

TEST(Camera, FrameBoundsSeesTheWholeBox) {
  const glm::vec3 lo(0, -0.5f, -1), hi(4, 0.5f, 3);
  const OrbitCamera c = frame_bounds(lo, hi);
  const glm::mat4 m = c.projection(16.0f / 9.0f) * c.view();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    const glm::vec4 clip = m * glm::vec4(p, 1);
    ASSERT_GT(clip.w, 0.0f);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << "corner " << corner;
    EXPECT_GT(clip.z / clip.w, -1.0f);
    EXPECT_LT(clip.z / clip.w, 1.0f);
  }
}

TEST(SyntheticWave, GridIsConsistentAndDeterministic) {
  SyntheticWave w;
  w.lines = 5;
  w.samples = 7;
  w.sprites = 10;
  FrameGeometry a, b;
  make_synthetic_frame(w, 0.5, a);
  make_synthetic_frame(w, 0.5, b);
  ASSERT_EQ(a.vertices.size(), 35u);
  ASSERT_EQ(a.indices.size(), 4u * 6u * 6u);
  for (uint32_t i : a.indices) EXPECT_LT(i, a.vertices.size());
  for (const SurfaceVertex& v : a.vertices) {
    EXPECT_NEAR(v.nx * v.nx + v.ny * v.ny + v.nz * v.nz, 1.0f, 1e-4f);
    EXPECT_GT(v.ny, 0.0f);
  }
  EXPECT_EQ(a.sprites.size(), 10u);
  EXPECT_EQ(0, std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(SurfaceVertex)));
  // Triangles face up (+y), as FrameGeometry's winding rule says: counter-clockwise from outside.
  const SurfaceVertex &p = a.vertices[a.indices[0]], &q = a.vertices[a.indices[1]], &r = a.vertices[a.indices[2]];
  const glm::vec3 n = glm::cross(glm::vec3(q.px - p.px, q.py - p.py, q.pz - p.pz),
                                 glm::vec3(r.px - p.px, r.py - p.py, r.pz - p.pz));
  EXPECT_GT(n.y, 0.0f);
}

}  // namespace
}  // namespace breakwave::engine
