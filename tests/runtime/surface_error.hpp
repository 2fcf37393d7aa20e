// Surface error between two builds of the same wave: the distance from every vertex of a
// reference FrameGeometry (full quality) to the nearest triangle of another (a level of
// detail), in metres and in screen pixels for a stated camera. Used by lod_error (the
// measurement) and by the planner's test (tests/bake/plan_test.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "breakwave/frame_geometry.hpp"

namespace breakwave::testing {

// A pinhole camera: an error e at distance d from the eye, across the view ray, covers
// e / d * focal_px pixels, focal_px = height / (2 tan(fov_y / 2)). Errors along the ray
// cover fewer, so the pixel figures are upper bounds.
struct ErrorCamera {
  std::array<float, 3> eye{};
  float fov_y_degrees = 50.0f;  // breakwave-play's and breakwave-bench's camera
  uint32_t height_px = 720;
  double focal_px() const;
};

struct SurfaceError {
  size_t samples = 0;
  double rms_m = 0, p99_m = 0, max_m = 0;     // metres (the geometry's units)
  double rms_px = 0, p99_px = 0, max_px = 0;  // pixels at the camera
};

// Accumulates over frames; result() summarises every sample so far.
class SurfaceErrorMeter {
 public:
  explicit SurfaceErrorMeter(ErrorCamera camera) : camera_(camera) {}
  // Vertices of `reference` outside the z range of `lod`'s triangles (culled lines) are skipped.
  void add(const FrameGeometry& reference, const FrameGeometry& lod);
  SurfaceError result() const;

 private:
  ErrorCamera camera_;
  std::vector<double> metres_, pixels_;
};

}  // namespace breakwave::testing
