// FrameGeometry: what WaveInstance::build() produces each frame, and what a renderer draws.
// The caller owns it and reuses it every frame; buffers grow only on first use.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace breakwave {

// One surface vertex, interleaved for a direct GPU upload (28 bytes).
struct SurfaceVertex {
  float px, py, pz;  // world position [m]
  float nx, ny, nz;  // unit normal
  float foam;        // 0 = clear water, 1 = full foam
};

// One spray sprite (44 bytes). Draw it soft (a round falloff), optionally stretched along its
// velocity (motion blur). Opacity already fades over the sprite's life.
struct SpraySprite {
  float x, y, z;                 // world position [m]
  float size;                    // world-space diameter [m]
  float r, g, b, a;              // colour and opacity
  float vx = 0, vy = 0, vz = 0;  // world velocity [m/s] (0 from writers that do not set it)
};

// Per-frame counts and the time of each build phase [ms], filled by build().
struct FrameStats {
  uint32_t lines_total = 0;  // lines in the instance
  uint32_t lines_built = 0;  // lines in view after culling and thinning
  uint32_t triangles = 0;
  uint32_t vertices = 0;
  uint32_t sprites = 0;
  double advance_ms = 0;
  double tiling_ms = 0;
  double smoothing_ms = 0;
  double normals_ms = 0;
  double spray_ms = 0;
};

// Caller-owned output of WaveInstance::build_into (e.g. mapped GPU memory), each at least
// WaveInstance::output_bounds() long.
struct FrameSpans {
  std::span<SurfaceVertex> vertices;
  std::span<uint32_t> indices;  // triangle list, as FrameGeometry's
  std::span<SpraySprite> sprites;
  std::span<std::array<float, 3>> velocities;  // optional, one per vertex [m/s]; empty: none
};

// Vertex, index and sprite counts: a build's output, or the most any build can write.
struct FrameCounts {
  size_t vertices = 0, indices = 0, sprites = 0;
};

struct FrameGeometry {
  std::vector<SurfaceVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  std::vector<SpraySprite> sprites;
  FrameStats stats;
};

}  // namespace breakwave
