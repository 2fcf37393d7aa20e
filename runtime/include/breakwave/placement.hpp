// Where a wave sits in a game's world, and what the water queries and bounds return.
//
// The runtime builds in the flume's frame (x from the paddle towards the shore, y up from the
// tank floor, z along the crest, all x world_scale). A placement maps that frame into the world:
//   straight (no coast): world = position + R_y(heading) * (x, y, z);
//   along a coast: line k lies at arc length z_k = k * line_spacing * world_scale along the
//   coast curve C (given in the placement's frame, then moved by position and heading), and
//   a vertex at flume x lies at C(z_k) + x * N(z_k), N the curve's normal (the direction the
//   wave travels: the tangent turned clockwise seen from above, +x for a coast along +z).
// The curve is the centripetal Catmull-Rom spline through the coast points; flume x = 0 (the
// paddle side) lies on it. Its radius of curvature must exceed the wave's offshore extent (the
// largest |x| of any outline), else the lines would cross on the inside of the bend.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace breakwave {

// Blends the surface to still water at its open edges, so that an ocean drawn at
// WaveInstance::still_water_level() meets it without a seam. Off (0) by default.
struct EdgeTaper {
  float crest_ends = 0;  // [m] world: the first and last lines' heights blend to still water
                         //   over this distance along z (smoothstep)
  float offshore = 0;    // [m] world: the paddle-side end of each outline blends to still
                         //   water over this distance along x (smoothstep)
};

struct WavePlacement {
  std::array<float, 3> position{};  // [m] world position of the flume origin (x = 0, y = 0, z = 0)
  float heading = 0;                // [rad] rotation about +y: world = R_y(heading) * flume
  // Optional: (x, z) points of the coast curve in the placement's frame [m]; empty = straight.
  std::vector<std::array<float, 2>> coast;
  EdgeTaper taper;
};

// One water query's answer (WaveInstance::sample_water).
struct WaterSample {
  float height = 0;                      // [m] world y of the top of the water surface
  std::array<float, 3> normal{0, 1, 0};  // unit surface normal (world)
  std::array<float, 3> velocity{};       // [m/s] the water's velocity normal to the surface
  bool on_wave = false;  // false: (x, z) is off the wave: still-water level, normal up, no velocity
};

// An axis-aligned box in world space [m].
struct WorldBox {
  std::array<float, 3> lo{}, hi{};
};

}  // namespace breakwave
